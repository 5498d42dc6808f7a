# HDF5 states, states.xdmf, restart and the state tools (label io).
blast_add_test(test_io io
  state_roundtrip_test.cpp
  state_errors_test.cpp
  xdmf_test.cpp
  resume_test.cpp
  state_params_test.cpp
  io_cli_test.cpp
  interrupt_test.cpp
  replay_test.cpp
  growing_states_test.cpp)
target_link_libraries(test_io PRIVATE blast_io)
target_compile_definitions(test_io PRIVATE BLAST_EXECUTABLE="$<TARGET_FILE:blast>")
add_dependencies(test_io blast)
