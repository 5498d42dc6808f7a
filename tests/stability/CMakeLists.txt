# Issue 8's hard cases (label stability): each runs to its end time and checks positivity in
# every cell and particle, the conserved totals and the error against the exact answer.
blast_add_test(test_stability_fvm stability fvm_shock_tubes_test.cpp fvm_2d_test.cpp)
blast_add_test(test_stability_sph stability sph_charge_test.cpp)
# SPH and the hybrid on the hard cases: minutes of CPU, so their label is stability-long
# (`ctest -L stability` still selects them); the sanitized pass (`-L '^(unit|stability)$'`)
# leaves them out, where they would take hours.
blast_add_test(test_stability_particles stability-long particle_shock_tubes_test.cpp
               particle_2d_test.cpp charges_test.cpp planar_blast_test.cpp)
