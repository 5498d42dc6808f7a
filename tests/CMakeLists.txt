# Catch2 tests, registered with CTest and labelled (unit, regression, ...).
# Each room has its own tests/<room>/CMakeLists.txt calling blast_add_test().
if(NOT BLAST_BUILD_TESTS)
  add_subdirectory(fuzz)  # a fuzzing build without the test suite: the fuzz targets alone
  return()
endif()
include(Catch)
add_library(blast_test_main OBJECT test_main.cpp)
target_link_libraries(blast_test_main PUBLIC Catch2::Catch2)

# The executables of the unit and stability tests, for the sanitizer pass of CI
# (`cmake --build build-sanitize --target unit_and_stability_tests`, tools/setup.sh sanitize):
# it builds these alone, and a new test of either label joins it without a list to update.
add_custom_target(unit_and_stability_tests)

# blast_add_test(NAME LABEL sources...): one executable, each TEST_CASE a CTest test.
function(blast_add_test name label)
  if(label STREQUAL "unit" OR label STREQUAL "stability")
    add_dependencies(unit_and_stability_tests ${name})
  endif()
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:blast_test_main>)
  target_link_libraries(${name} PRIVATE blast_sim Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE BLAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # ctest -j runs tests side by side: OpenMP threads must sleep, not spin, while they wait, or
  # two tests with two threads each on two cores slow each other down many times over.
  # --warn NoTests: a CTest entry whose filter matches no test case (a name CTest split at a
  # semicolon) fails instead of passing without running anything.
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

foreach(room riemann scene fvm run timestep domain reference sph hybrid io render stability tools fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
