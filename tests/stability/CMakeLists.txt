# Issue 8's hard cases (label stability): each runs to its end time and checks positivity in
# every cell and particle, the conserved totals and the error against the exact answer.
blast_add_test(test_stability_fvm stability fvm_shock_tubes_test.cpp fvm_2d_test.cpp)
blast_add_test(test_stability_sph stability sph_charge_test.cpp)
blast_add_test(test_stability_particles stability particle_shock_tubes_test.cpp
               particle_2d_test.cpp charges_test.cpp)
