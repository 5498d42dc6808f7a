// The EGL back end in a build without EGL (render/CMakeLists.txt compiles this file instead of
// egl_context.cpp when pkg-config finds no egl).
#include <stdexcept>

#include "render/gl/egl_context.hpp"

namespace blast::render {

bool egl_backend_available() {
  return false;
}

std::unique_ptr<GlContext> create_egl_context() {
  throw std::runtime_error(
      "this build has no EGL back end (install libegl-dev and reconfigure); use backend = "
      "\"osmesa\"");
}

}  // namespace blast::render
