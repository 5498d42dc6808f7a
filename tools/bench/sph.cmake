# bench_sph: particle-updates per second of one GSPH step (tools/bench/sph_benchmark.cpp), and
# the floors of its two commonest operations (sph_floor_benchmark.cpp).
# Included from tools/bench/CMakeLists.txt: include(${CMAKE_CURRENT_SOURCE_DIR}/sph.cmake)
add_executable(bench_sph ${CMAKE_CURRENT_LIST_DIR}/sph_benchmark.cpp
                         ${CMAKE_CURRENT_LIST_DIR}/sph_floor_benchmark.cpp)
target_link_libraries(bench_sph PRIVATE blast_sim benchmark::benchmark)
target_compile_options(bench_sph PRIVATE ${BLAST_OPT_FLAGS})
