# Fuzz targets (libFuzzer, with -DBLAST_BUILD_FUZZERS=ON and clang) and the replay of their
# corpus through the same entry points, a unit test of every build. See README.md here.
if(BLAST_BUILD_TESTS)
  blast_add_test(test_fuzz_corpus unit corpus_replay_test.cpp fuzz_entries.cpp)
  target_link_libraries(test_fuzz_corpus PRIVATE blast_io)
  target_compile_definitions(test_fuzz_corpus PRIVATE
                             BLAST_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
endif()

if(BLAST_BUILD_FUZZERS)
  foreach(target scene state)
    add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_entries.cpp)
    target_link_libraries(fuzz_${target} PRIVATE blast_io)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
