# The paper's time-step schedule (Eq. 25) against hand-computed steps, alone and in TimeControl.
blast_add_test(test_timestep unit timestep_schedule_test.cpp)
