# bench_io: write / read throughput of the HDF5 state files (1024^2 grid, 1M particles,
# compressed and not). Included from tools/bench/CMakeLists.txt.
add_executable(bench_io ${CMAKE_CURRENT_LIST_DIR}/io_benchmark.cpp)
target_link_libraries(bench_io PRIVATE blast_io benchmark::benchmark)
target_compile_options(bench_io PRIVATE ${BLAST_OPT_FLAGS})
