# bench_render (Google Benchmark): time per 1024^2 frame with 1M SPH particles (context made
# once, PNG excluded), its phases as counters, and PNG encoding at zlib levels 1 and 6.
# Never part of the test suite: build/render/bench/bench_render
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE blast_render benchmark::benchmark)
target_compile_options(bench_render PRIVATE ${BLAST_OPT_FLAGS})
