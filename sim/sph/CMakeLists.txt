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
  mass_splitting.cpp
  neighbour_list.cpp
  outflow_buffer.cpp
  pair_hllc.cpp
  pair_riemann.cpp
  particle_probes.cpp
  particles.cpp
  sph_params.cpp
  sph_simulation.cpp)
# The batched Riemann solver's SIMD loops (pair_riemann.cpp, pair_hllc.cpp) call sqrt and select
# between branches that divide: GCC vectorises them only with -fno-math-errno and
# -fno-trapping-math, which BLAST_OPT_FLAGS (the top CMakeLists.txt) give every file.
