# Catch2 tests, registered with CTest and labelled (unit, regression, ...).
include(Catch)
add_library(blast_test_main OBJECT test_main.cpp)
target_link_libraries(blast_test_main PUBLIC Catch2::Catch2)

# blast_add_test(NAME LABEL sources...)
function(blast_add_test name label)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:blast_test_main>)
  target_link_libraries(${name} PRIVATE blast_sim Catch2::Catch2)
  catch_discover_tests(${name} PROPERTIES LABELS ${label})
endfunction()
