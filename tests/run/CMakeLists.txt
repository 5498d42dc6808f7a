blast_add_test(test_run unit time_control_test.cpp run_loop_test.cpp)
