# The renderer: colour maps, PNG, text, ticks, splatting, frames through OSMesa (and EGL when
# built), lineouts, the render observer, scene keys and `blast animate`.
blast_add_test(test_render render
  colormap_test.cpp
  png_test.cpp
  text_test.cpp
  ticks_test.cpp
  splat_test.cpp
  frame_test.cpp
  lineout_test.cpp
  line_plot_test.cpp
  render_observer_test.cpp
  render_params_test.cpp
  animate_test.cpp)
target_link_libraries(test_render PRIVATE blast_render)
