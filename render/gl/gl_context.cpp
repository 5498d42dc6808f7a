// See gl_context.hpp: what the back ends share, and the choice between them.
#include "render/gl/gl_context.hpp"

#include <stdexcept>

#include "render/gl/egl_context.hpp"
#include "render/gl/osmesa_context.hpp"

namespace blast::render {

void GlContext::load(const GlProcLoader& loader) {
  gl_ = load_gl_api(loader);
}

std::string GlContext::description() const {
  auto text = [this](GLenum what) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(what));
    return std::string(s ? s : "?");
  };
  return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa:
      return create_osmesa_context();
    case GlBackend::egl:
      return create_egl_context();
    case GlBackend::automatic:
      break;
  }
  try {
    return create_osmesa_context();
  } catch (const std::exception& osmesa_error) {
    if (!egl_backend_available()) throw;
    try {
      return create_egl_context();
    } catch (const std::exception& egl_error) {
      throw std::runtime_error(std::string(osmesa_error.what()) + "; and " + egl_error.what());
    }
  }
}

}  // namespace blast::render
