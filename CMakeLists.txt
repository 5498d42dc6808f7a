cmake_minimum_required(VERSION 3.25)
project(blast VERSION 0.1.0 LANGUAGES CXX)

# A headless hybrid FVM-SPH blast simulator (Myers et al., Front. Phys. 2024).
# Every dependency is a Debian 12 package; a missing one stops the configure step with the
# package name to install (see README.md, "Fresh machine").

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLAST_BUILD_TESTS "Build the Catch2 test suite" ON)
option(BLAST_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(BLAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BLAST_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(BLAST_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; implies the sanitizers)" OFF)

# Hot loops are written to vectorise; -O3 and the CPU's vector width matter for them.
# No fused multiply-adds: contraction would make the x and y sweeps round differently and break
# the bit-for-bit x/y symmetry that the tests check.
# -fno-trapping-math changes no result (we never enable floating-point traps) but lets GCC 12
# if-convert a select next to floating-point work: without it the kernel's cut-off (and the
# pair solver's branch-free selects) keep the neighbour loops scalar, `omp simd` or not
# (bench_sph, 100k particles, one thread: the pilot density 0.35 -> 0.17 s, the summation
# density 2.4x faster, HLLC steps 1.7x).
# -fno-math-errno changes no result either (nothing reads errno after a math call); without it
# GCC keeps every loop with a std::sqrt scalar ("control flow in loop": a call to sqrt for
# negative arguments, to set errno). It used to be set file by file (the FVM sweeps, the GSPH
# pair loop), and a benchmark that instantiated the inline pair Riemann batch elsewhere got a
# scalar copy, which the linker then kept for the whole program: 1.0e7 problems a second
# against 4.5e7 (bench_sph --benchmark_filter=floor). States of sedov-sph, seed-blast and
# sod-hybrid and every fvm_bit_check case are bit for bit as with the per-file flags.
set(BLAST_OPT_FLAGS -O3 -ffp-contract=off -fno-trapping-math -fno-math-errno)
if(BLAST_NATIVE)
  list(APPEND BLAST_OPT_FLAGS -march=native)
endif()

include(cmake/Dependencies.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
if(BLAST_BUILD_FUZZERS)
  # libFuzzer ships with clang; every object gets its coverage instrumentation, and the fuzz
  # executables link its main (tests/fuzz/CMakeLists.txt). Findings are only worth having
  # with ASan and UBSan watching.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BLAST_BUILD_FUZZERS needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ "
                        "(Debian 12: apt-get install clang libclang-rt-14-dev)")
  endif()
  set(BLAST_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(BLAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(sim)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(tools)
if(BLAST_BUILD_TESTS OR BLAST_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
