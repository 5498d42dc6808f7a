# The `blast` command: a thin front over the libraries, one subcommand per file.
add_executable(blast blast.cpp run_command.cpp inspect_command.cpp resume.cpp replay_command.cpp
               animate_command.cpp render_observer_factory.cpp study_command.cpp
               study/resource_meter.cpp study/study_runner.cpp study/study_report.cpp
               study/study_plot.cpp scene_run.cpp compare_command.cpp compare/csv_table.cpp
               compare/compare_runner.cpp compare/compare_data.cpp compare/compare_report.cpp
               compare/compare_plots.cpp)
target_include_directories(blast PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blast PRIVATE blast_io blast_sim blast_render CLI11::CLI11)
target_compile_options(blast PRIVATE ${BLAST_OPT_FLAGS})

if(BLAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
