target_sources(blast_sim PRIVATE boundary.cpp ctu_solver.cpp ctu_rows.cpp riemann_rows.cpp
                                 health_check.cpp initial_conditions.cpp region_area.cpp)
# The CTU sweeps' loops must vectorise, square roots included; with errno semantics GCC keeps
# every sqrt scalar. No result changes (sqrt is exact either way) and nothing here reads errno.
set_source_files_properties(ctu_solver.cpp ctu_rows.cpp riemann_rows.cpp
                            TARGET_DIRECTORY blast_sim PROPERTIES COMPILE_OPTIONS -fno-math-errno)
