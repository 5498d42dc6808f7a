// See gl_objects.hpp.
#include "render/gl/gl_objects.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace blast::render {

GlTexture::GlTexture(const GlApi& gl) : gl_(gl) {
  gl_.GenTextures(1, &id_);
}
GlTexture::~GlTexture() {
  gl_.DeleteTextures(1, &id_);
}

void GlTexture::bind(int unit) const {
  gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  gl_.BindTexture(GL_TEXTURE_2D, id_);
}

void GlTexture::upload(int unit, GLint internal_format, int width, int height, GLenum format,
                       GLenum type, const void* pixels) {
  bind(unit);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of R8 and R32F textures are not 4-aligned
  if (width == width_ && height == height_ && internal_format == internal_format_) {
    gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, type, pixels);
    return;
  }
  gl_.TexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, pixels);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  width_ = width;
  height_ = height;
  internal_format_ = internal_format;
  check_gl(gl_, "texture upload");
}

namespace {

GLuint compile(const GlApi& gl, GLenum kind, std::string_view source) {
  const GLuint shader = gl.CreateShader(kind);
  const char* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::vector<char> log(4096);
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string(kind == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader: " + log.data());
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const GlApi& gl, std::string_view vertex_source,
                     std::string_view fragment_source)
    : gl_(gl) {
  const GLuint vertex = compile(gl, GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    gl.DeleteShader(vertex);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vertex);
  gl.AttachShader(id_, fragment);
  gl.LinkProgram(id_);
  gl.DeleteShader(vertex);  // flagged; freed with the program
  gl.DeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::vector<char> log(4096);
    gl.GetProgramInfoLog(id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(id_);
    throw std::runtime_error(std::string("shader link: ") + log.data());
  }
}

GlProgram::~GlProgram() {
  gl_.DeleteProgram(id_);
}

GLint GlProgram::uniform(const char* name) const {
  return gl_.GetUniformLocation(id_, name);
}

GlVertexArray::GlVertexArray(const GlApi& gl) : gl_(gl) {
  gl_.GenVertexArrays(1, &id_);
}
GlVertexArray::~GlVertexArray() {
  gl_.DeleteVertexArrays(1, &id_);
}
void GlVertexArray::bind() const {
  gl_.BindVertexArray(id_);
}

GlFramebuffer::GlFramebuffer(const GlApi& gl) : gl_(gl) {
  gl_.GenFramebuffers(1, &framebuffer_);
  gl_.GenRenderbuffers(1, &colour_);
}

GlFramebuffer::~GlFramebuffer() {
  gl_.DeleteFramebuffers(1, &framebuffer_);
  gl_.DeleteRenderbuffers(1, &colour_);
}

void GlFramebuffer::bind(int width, int height) {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (width == width_ && height == height_) return;
  gl_.BindRenderbuffer(GL_RENDERBUFFER, colour_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("the off-screen framebuffer is incomplete");
  }
  width_ = width;
  height_ = height;
  check_gl(gl_, "framebuffer");
}

}  // namespace blast::render
