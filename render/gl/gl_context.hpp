// The off-screen OpenGL context behind a small interface, so that the renderer does not care
// which library made it: OSMesa (Debian libosmesa6-dev; removed from Mesa in 25.1) or EGL on
// Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe). Both give a 3.3 core
// context; the renderer draws into its own framebuffer object and reads it back, so neither
// needs a window or a default framebuffer. Contexts are RAII objects: destroying one releases
// it (and its display).
#pragma once

#include <memory>
#include <string>

#include "render/gl/gl_api.hpp"
#include "scene/render_controls.hpp"

namespace blast::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current on this thread.
  virtual void make_current() = 0;
  /// "OSMesa" or "EGL surfaceless".
  [[nodiscard]] virtual std::string backend() const = 0;

  [[nodiscard]] const GlApi& gl() const { return gl_; }
  /// GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15...)".
  [[nodiscard]] std::string description() const;

 protected:
  GlContext() = default;
  /// Derived constructors call this once the context is current.
  void load(const GlProcLoader& loader);

 private:
  GlApi gl_;
};

/// Whether this build has the EGL back end.
[[nodiscard]] bool egl_backend_available();

/// A 3.3 core context from the chosen back end (automatic: OSMesa, else EGL). Throws
/// std::runtime_error saying what failed.
[[nodiscard]] std::unique_ptr<GlContext> create_gl_context(GlBackend backend);

}  // namespace blast::render
