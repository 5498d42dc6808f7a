# Performance tools for the numerics (built with BLAST_BUILD_BENCHMARKS).
#   bench_fvm      Google Benchmark: zone-updates per second of one CtuSolver::advance(dt).
#   fvm_bit_check  Runs a few fixed FVM problems and writes / compares their final states bit for
#                  bit, so that an optimisation of the solver can be shown to change no result.
add_executable(bench_fvm fvm_benchmark.cpp)
target_link_libraries(bench_fvm PRIVATE blast_sim benchmark::benchmark)
target_compile_options(bench_fvm PRIVATE ${BLAST_OPT_FLAGS})

add_executable(fvm_bit_check fvm_bit_check.cpp)
target_link_libraries(fvm_bit_check PRIVATE blast_sim)
target_compile_options(fvm_bit_check PRIVATE ${BLAST_OPT_FLAGS})
include(${CMAKE_CURRENT_SOURCE_DIR}/io_benchmark.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sph.cmake)
