blast_add_test(test_reference unit sedov_taylor_test.cpp)
