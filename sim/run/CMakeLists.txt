target_sources(blast_sim PRIVATE fvm_simulation.cpp time_control.cpp run_loop.cpp probes.cpp
                                 progress.cpp)
