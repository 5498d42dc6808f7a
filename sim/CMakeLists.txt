# blast_sim: the numerics and the scene model. No OpenGL, no HDF5, no command line here.
add_library(blast_sim
  riemann/exact.cpp
  riemann/hllc.cpp
)
target_include_directories(blast_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blast_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus)
target_compile_options(blast_sim PRIVATE -O3 -march=x86-64-v2)
