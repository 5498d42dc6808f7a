# Tests of the `blast` command as a user meets it, and a smoke run of every shipped scene.
blast_add_test(test_cli tools cli_test.cpp)
target_compile_definitions(test_cli PRIVATE BLAST_EXECUTABLE="$<TARGET_FILE:blast>")
add_dependencies(test_cli blast)

# Every scene in scenes/ runs a few steps (label smoke). New scene files are picked up when
# CMake re-runs (CONFIGURE_DEPENDS).
file(GLOB_RECURSE blast_scene_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
foreach(scene_file ${blast_scene_files})
  file(RELATIVE_PATH scene_name ${PROJECT_SOURCE_DIR}/scenes ${scene_file})
  string(REPLACE ".toml" "" scene_name ${scene_name})
  if(scene_name MATCHES "^(studies|compare)/")
    continue()  # study and compare files are not scenes
  endif()
  add_test(NAME smoke.${scene_name}
           COMMAND blast run ${scene_file} --set time.max_steps=3 --quiet
                   --output ${CMAKE_BINARY_DIR}/smoke-runs)
  set_tests_properties(smoke.${scene_name} PROPERTIES LABELS smoke TIMEOUT 300)
endforeach()

# The README's scene reference is generated from the code's parameter lists; keep it current.
add_test(NAME readme.scene_reference
         COMMAND ${CMAKE_COMMAND} -DBLAST=$<TARGET_FILE:blast> -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_reference.cmake)
set_tests_properties(readme.scene_reference PROPERTIES LABELS tools)

# `blast study`: tiny studies run end to end, and the study file's error messages.
blast_add_test(test_study tools study_test.cpp)
target_link_libraries(test_study PRIVATE blast_render)
target_compile_definitions(test_study PRIVATE BLAST_EXECUTABLE="$<TARGET_FILE:blast>")
add_dependencies(test_study blast)
blast_add_test(test_study_unit unit study_analysis_test.cpp study_points_test.cpp)

# `blast compare`: a tiny comparison end to end, --reuse, and the compare file's error messages.
blast_add_test(test_compare tools compare_test.cpp)
target_link_libraries(test_compare PRIVATE blast_render)
target_compile_definitions(test_compare PRIVATE BLAST_EXECUTABLE="$<TARGET_FILE:blast>")
add_dependencies(test_compare blast)
blast_add_test(test_compare_unit unit compare_analysis_test.cpp compare_files_test.cpp)
