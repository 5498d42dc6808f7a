# The particle solver: GSPH (Godunov SPH) with its kernels, neighbour search, ghosts and the
# [sph] scene section.
target_sources(blast_sim PRIVATE
  cell_list.cpp
  density.cpp
  ghosts.cpp
  gradients.cpp
  gsph_forces.cpp
  gsph_solver.cpp
  lattice.cpp
  lattice_growth.cpp
  neighbour_list.cpp
  particle_probes.cpp
  particles.cpp
  sph_params.cpp
  sph_simulation.cpp)
