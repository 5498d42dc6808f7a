# blast_sim: the numerics and the scene model. No OpenGL, no HDF5, no command line here.
# Each room (folder) lists its own sources in its CMakeLists.txt with target_sources().
add_library(blast_sim)
target_include_directories(blast_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blast_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus)
target_compile_options(blast_sim PRIVATE ${BLAST_OPT_FLAGS})

foreach(room riemann scene fvm run reference sph hybrid methods timestep domain study compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()

add_subdirectory(io)
