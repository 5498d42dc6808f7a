// The EGL back end of GlContext: Mesa's surfaceless platform, no window, no surface.
#pragma once

#include <memory>

#include "render/gl/gl_context.hpp"

namespace blast::render {

/// Throws std::runtime_error naming the EGL step that failed.
[[nodiscard]] std::unique_ptr<GlContext> create_egl_context();

}  // namespace blast::render
