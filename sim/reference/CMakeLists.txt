target_sources(blast_sim PRIVATE riemann_reference.cpp sedov_taylor.cpp)
target_sources(blast_sim PRIVATE radial_solver.cpp)
