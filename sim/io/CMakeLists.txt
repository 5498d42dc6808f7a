# blast_io: everything that writes or reads files (run directory, probes, later HDF5 states).
# The numerics in blast_sim never include it.
add_library(blast_io run_directory.cpp probe_writer.cpp run_log.cpp
  hdf5_handles.cpp hdf5_io.cpp state_writer.cpp state_reader.cpp state_directory.cpp
  xdmf_writer.cpp state_observer.cpp saved_state.cpp)
target_include_directories(blast_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(blast_io PUBLIC blast_sim)

# HDF5 states through the C library (not its C++ API). QUIET so that a missing library gets the
# project's message with the Debian package to install.
# FindHDF5 test-compiles a C program, so C is enabled here (the project itself is C++).
enable_language(C)
find_package(HDF5 QUIET COMPONENTS C)
blast_require(HDF5_FOUND "HDF5 (C library)" libhdf5-dev)
target_link_libraries(blast_io PUBLIC hdf5::hdf5)
target_compile_options(blast_io PRIVATE ${BLAST_OPT_FLAGS})

# The [states] scene section is scene-model code without I/O: the parser in blast_sim
# validates it, so it is built into blast_sim (as fvm/fvm_params.cpp is).
target_sources(blast_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/state_params.cpp)

# Provenance: the git revision (taken at every build, sim/io/git_revision.cmake) and the flags,
# recorded in every run's log and state.
set(BLAST_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/git_revision.cpp)
add_custom_target(blast_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BLAST_REVISION_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${BLAST_REVISION_SOURCE}
  VERBATIM)
target_sources(blast_io PRIVATE ${BLAST_REVISION_SOURCE})
add_dependencies(blast_io blast_git_revision)
string(REPLACE ";" " " BLAST_FLAGS_TEXT "${CMAKE_BUILD_TYPE} ${BLAST_OPT_FLAGS}")
set_source_files_properties(run_log.cpp PROPERTIES COMPILE_DEFINITIONS
  "BLAST_PROJECT_VERSION=\"${PROJECT_VERSION}\";BLAST_BUILD_FLAGS=\"${BLAST_FLAGS_TEXT}\"")
