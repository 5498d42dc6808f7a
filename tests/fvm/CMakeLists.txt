blast_add_test(test_fvm_unit unit eos_test.cpp boundary_test.cpp region_area_test.cpp)
blast_add_test(test_fvm_regression regression sod_test.cpp smooth_wave_test.cpp sedov_test.cpp
               conservation_test.cpp)
