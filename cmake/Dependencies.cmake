# Finds every dependency; a missing one fails with the Debian package that provides it.

macro(blast_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found. On Debian 12: apt-get install ${package}")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
blast_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

find_package(tomlplusplus 3 QUIET)
blast_require(tomlplusplus_FOUND "toml++" libtomlplusplus-dev)

find_package(CLI11 QUIET)
blast_require(CLI11_FOUND "CLI11" libcli11-dev)

find_package(OpenMP QUIET COMPONENTS CXX)
blast_require(OpenMP_CXX_FOUND "OpenMP for C++" "g++ (libgomp)")

if(BLAST_BUILD_TESTS)
  find_package(Catch2 2 QUIET)
  blast_require(Catch2_FOUND "Catch2 v2" catch2)
endif()

if(BLAST_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  blast_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()
