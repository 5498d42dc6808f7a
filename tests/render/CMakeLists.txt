# The renderer: scene keys so far.
blast_add_test(test_render render render_params_test.cpp)
