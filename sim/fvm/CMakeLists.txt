target_sources(blast_sim PRIVATE boundary.cpp ctu_solver.cpp health_check.cpp
                                 initial_conditions.cpp)
