target_sources(blast_sim PRIVATE flagging.cpp coupling_regions.cpp grid_transfer.cpp
                                 injection_map.cpp hybrid_params.cpp hybrid_simulation.cpp
                                 hybrid_deposit.cpp hybrid_regions.cpp hybrid_probes.cpp
                                 budget_mixing.cpp)
