# blast_render: the headless in-situ renderer (frames, lineout plots, animation). It reads the
# simulation through the observer interface and never changes it.
#
# OpenGL comes from OSMesa alone (pkg-config osmesa) and every gl* call goes through entry
# points loaded from the context: never link libGL (CMake's OpenGL::GL) next to libOSMesa, the
# calls would reach a dispatcher without a context and every frame would be black. EGL
# (surfaceless) is a second, optional back end, built when pkg-config finds egl (libegl-dev).

find_package(PkgConfig QUIET)
blast_require(PKG_CONFIG_FOUND "pkg-config" pkg-config)
pkg_check_modules(BLAST_OSMESA QUIET IMPORTED_TARGET osmesa)
blast_require(BLAST_OSMESA_FOUND "OSMesa (off-screen Mesa OpenGL)" libosmesa6-dev)
find_path(BLAST_GL_CORE_HEADER GL/glcorearb.h)
blast_require(BLAST_GL_CORE_HEADER "the OpenGL core headers (GL/glcorearb.h)" libgl-dev)
find_package(PNG QUIET)
blast_require(PNG_FOUND "libpng" libpng-dev)
find_package(Freetype QUIET)
blast_require(FREETYPE_FOUND "FreeType 2" libfreetype-dev)
pkg_check_modules(BLAST_EGL QUIET IMPORTED_TARGET egl)

add_library(blast_render
  image.cpp
  atomic_file.cpp
  png_io.cpp
  colormap.cpp
  colormap_tables.cpp
  colour_scale.cpp
  ticks.cpp
  view_window.cpp
  field_values.cpp
  particle_splat.cpp
  particle_layer.cpp
  removed_particles.cpp
  frame_layout.cpp
  frame_decorations.cpp
  frame_renderer.cpp
  render_observer.cpp
  animate.cpp
  text/font.cpp
  text/freetype_font.cpp
  text/embedded_font.cpp
  text/text_painter.cpp
  gl/gl_api.cpp
  gl/gl_context.cpp
  gl/gl_objects.cpp
  gl/osmesa_context.cpp
  gl/field_pass.cpp
  lineout/lineout_sampler.cpp
  lineout/plot_canvas.cpp
  lineout/line_plot.cpp
  lineout/lineout_writer.cpp)
target_include_directories(blast_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(blast_render PUBLIC blast_sim PRIVATE PkgConfig::BLAST_OSMESA PNG::PNG
                                                           Freetype::Freetype)
target_compile_options(blast_render PRIVATE ${BLAST_OPT_FLAGS})
# The splat's loop over a batch of particles and the layer's loop over pixels vectorise only if
# GCC may evaluate both sides of a float select (the default, -ftrapping-math, keeps a possibly
# trapping comparison, division or conversion behind its branch). No floating-point exception
# is ever trapped here, and the option changes no result: the same bytes.
set_source_files_properties(particle_splat.cpp particle_layer.cpp PROPERTIES COMPILE_OPTIONS
                                                                             -fno-trapping-math)
if(BLAST_EGL_FOUND)
  target_sources(blast_render PRIVATE gl/egl_context.cpp)
  target_link_libraries(blast_render PRIVATE PkgConfig::BLAST_EGL)
  message(STATUS "blast: renderer back ends OSMesa and EGL (surfaceless)")
else()
  target_sources(blast_render PRIVATE gl/egl_missing.cpp)
  message(STATUS "blast: renderer back end OSMesa (no EGL: libegl-dev not found)")
endif()

if(BLAST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
