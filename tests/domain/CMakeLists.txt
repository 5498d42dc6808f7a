# Quadrant symmetry and the growing domain (paper sec. 5.1): the simulated part of the domain.
blast_add_test(test_domain regression quadrant_test.cpp growth_test.cpp sph_growth_test.cpp)
