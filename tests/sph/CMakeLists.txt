# SPH tests: kernels, neighbour search, the pair interaction, the outflow buffer and the [sph]
# section (unit, fast);
# conservation, Sod, Sedov, Noh and Toro's tests in particles (regression, small particle counts:
# about a minute together on two cores).
blast_add_test(test_sph_unit unit kernel_test.cpp neighbour_test.cpp pair_test.cpp
               pair_riemann_test.cpp sph_scene_test.cpp mass_splitting_test.cpp
               outflow_buffer_test.cpp)
blast_add_test(test_sph_regression regression conservation_test.cpp sod_test.cpp sedov_test.cpp
               toro_test.cpp)
# Noh's implosion is one of issue 8's hard cases (tests/stability covers the others).
blast_add_test(test_sph_noh stability noh_test.cpp)
