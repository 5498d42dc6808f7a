// RAII owners of GL objects (textures, shader programs, vertex arrays, framebuffers), so a
// failing frame never leaks GPU memory. Each holds the API table of the context that made it and
// must not outlive that context.
#pragma once

#include <string_view>

#include "render/gl/gl_api.hpp"

namespace blast::render {

class GlTexture {
 public:
  explicit GlTexture(const GlApi& gl);
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  /// Binds to texture unit `unit` and (re)defines a 2D image; nearest filtering, clamped, no
  /// mipmaps (complete for texelFetch). Keeps the storage when the size and format repeat.
  void upload(int unit, GLint internal_format, int width, int height, GLenum format, GLenum type,
              const void* pixels);
  void bind(int unit) const;

 private:
  const GlApi& gl_;
  GLuint id_ = 0;
  int width_ = 0, height_ = 0;
  GLint internal_format_ = 0;
};

/// A vertex and a fragment shader linked into a program; throws with the info log on failure.
class GlProgram {
 public:
  GlProgram(const GlApi& gl, std::string_view vertex_source, std::string_view fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  [[nodiscard]] GLuint id() const { return id_; }
  [[nodiscard]] GLint uniform(const char* name) const;

 private:
  const GlApi& gl_;
  GLuint id_ = 0;
};

class GlVertexArray {
 public:
  explicit GlVertexArray(const GlApi& gl);
  ~GlVertexArray();
  GlVertexArray(const GlVertexArray&) = delete;
  GlVertexArray& operator=(const GlVertexArray&) = delete;
  void bind() const;

 private:
  const GlApi& gl_;
  GLuint id_ = 0;
};

/// A framebuffer object with one RGBA8 colour renderbuffer, resized on demand.
class GlFramebuffer {
 public:
  explicit GlFramebuffer(const GlApi& gl);
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;
  /// Binds it as the draw and read framebuffer with a width x height colour buffer.
  void bind(int width, int height);

 private:
  const GlApi& gl_;
  GLuint framebuffer_ = 0, colour_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace blast::render
