// The OSMesa back end of GlContext (Mesa's off-screen interface, GL/osmesa.h).
#pragma once

#include <memory>

#include "render/gl/gl_context.hpp"

namespace blast::render {

/// Throws std::runtime_error when OSMesa cannot make a 3.3 core context.
[[nodiscard]] std::unique_ptr<GlContext> create_osmesa_context();

}  // namespace blast::render
