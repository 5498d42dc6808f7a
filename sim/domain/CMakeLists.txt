# The simulated part of the scene's domain: the quadrant of a centred blast (mirror symmetry),
# and the growing domain of the stand-alone FVM and SPH baselines (paper sec. 5.1).
target_sources(blast_sim PRIVATE symmetry.cpp growth_params.cpp domain_growth.cpp regrid.cpp)
