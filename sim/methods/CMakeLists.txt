target_sources(blast_sim PRIVATE simulation_factory.cpp)
