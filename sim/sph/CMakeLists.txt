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
  particle_probes.cpp
  particles.cpp
  sph_params.cpp
  sph_simulation.cpp)
# The batched Riemann solver's SIMD loops (pair_riemann.hpp) call sqrt and select between
# branches that divide: GCC vectorises them only when sqrt need not set errno and floating-point
# traps need not be preserved (nothing here reads either). Both flags leave every IEEE result
# as it is (no reassociation, no contraction); only the vectorisation needs them.
set_source_files_properties(gsph_forces.cpp pair_hllc.cpp TARGET_DIRECTORY blast_sim PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
