target_sources(blast_sim PRIVATE exact.cpp hllc.cpp)
