# The scene parser, validator, overrides, resolved output, reference text and shipped scenes.
blast_add_test(test_scene unit scene_parser_test.cpp scene_errors_test.cpp scene_files_test.cpp)
