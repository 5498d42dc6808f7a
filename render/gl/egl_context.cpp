// See egl_context.hpp. Steps (EGL 1.5; EGL_EXT_platform_base, EGL_MESA_platform_surfaceless,
// EGL_KHR_surfaceless_context, EGL_KHR_no_config_context):
//   1. the surfaceless display, 2. initialise it and bind the desktop OpenGL API,
//   3. a 3.3 core context (with a config if one fits, else without),
//   4. make it current with no surface; the renderer draws into a framebuffer object.
#include "render/gl/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace blast::render {
namespace {

std::runtime_error egl_failure(const char* step) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", eglGetError());
  return std::runtime_error(std::string("EGL: ") + step + " failed (error " + code + ")");
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    // 1.
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw egl_failure("eglGetPlatformDisplayEXT lookup");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw egl_failure("opening the surfaceless display");
    // 2.
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) throw egl_failure("eglInitialize");
    try {
      if (!eglBindAPI(EGL_OPENGL_API)) throw egl_failure("eglBindAPI(OpenGL)");
      // 3.
      const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR
      EGLint configs = 0;
      eglChooseConfig(display_, config_attributes, &config, 1, &configs);
      if (configs < 1) config = nullptr;
      const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                           3,
                                           EGL_CONTEXT_MINOR_VERSION,
                                           3,
                                           EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                           EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                           EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
      if (context_ == EGL_NO_CONTEXT) throw egl_failure("creating a 3.3 core context");
      // 4.
      make_current();
      load([](const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); });
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglContext() override { release(); }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw egl_failure("eglMakeCurrent without a surface");
    }
  }
  [[nodiscard]] std::string backend() const override { return "EGL surfaceless"; }

 private:
  void release() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

bool egl_backend_available() {
  return true;
}

std::unique_ptr<GlContext> create_egl_context() {
  return std::make_unique<EglContext>();
}

}  // namespace blast::render
