# blast_io: everything that writes or reads files (run directory, probes, later HDF5 states).
# The numerics in blast_sim never include it.
add_library(blast_io run_directory.cpp probe_writer.cpp run_log.cpp)
target_include_directories(blast_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(blast_io PUBLIC blast_sim)

# Provenance: the git revision and the flags, recorded in every run's log.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE BLAST_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT BLAST_GIT_REVISION)
  set(BLAST_GIT_REVISION "unknown")
endif()
string(REPLACE ";" " " BLAST_FLAGS_TEXT "${CMAKE_BUILD_TYPE} ${BLAST_OPT_FLAGS}")
set_source_files_properties(run_log.cpp PROPERTIES COMPILE_DEFINITIONS
  "BLAST_CODE_VERSION=\"${PROJECT_VERSION}-${BLAST_GIT_REVISION}\";BLAST_BUILD_FLAGS=\"${BLAST_FLAGS_TEXT}\"")
