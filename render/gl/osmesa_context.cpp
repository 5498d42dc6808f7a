// See osmesa_context.hpp. OSMesaCreateContextAttribs with a 3.3 core request gives GL 4.5 core
// on llvmpipe. OSMesa insists on a client colour buffer at make-current time; the renderer
// draws into its own framebuffer object, so a tiny one suffices.
#include "render/gl/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <array>
#include <stdexcept>

namespace blast::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) {
      throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    }
    make_current();
    load([](const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); });
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, k_side, k_side)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  [[nodiscard]] std::string backend() const override { return "OSMesa"; }

 private:
  static constexpr int k_side = 4;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, k_side * k_side * 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  return std::make_unique<OsMesaContext>();
}

}  // namespace blast::render
