target_sources(blast_sim PRIVATE boundary.cpp ctu_solver.cpp ctu_rows.cpp riemann_rows.cpp
                                 health_check.cpp initial_conditions.cpp region_area.cpp)
# The CTU sweeps' loops must vectorise, square roots included: with errno semantics GCC keeps
# every sqrt scalar, hence -fno-math-errno in BLAST_OPT_FLAGS (the top CMakeLists.txt).
