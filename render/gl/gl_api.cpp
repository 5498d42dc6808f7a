// See gl_api.hpp.
#include "render/gl/gl_api.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace blast::render {
namespace {

template <class Function>
void load(const GlProcLoader& loader, Function& function, const char* name) {
  GlProc proc = loader(name);
  if (!proc) throw std::runtime_error(std::string("OpenGL entry point missing: ") + name);
  function = reinterpret_cast<Function>(proc);
}

}  // namespace

GlApi load_gl_api(const GlProcLoader& f) {
  GlApi gl;
  load(f, gl.GetString, "glGetString");
  load(f, gl.GetError, "glGetError");
  load(f, gl.GetIntegerv, "glGetIntegerv");
  load(f, gl.Viewport, "glViewport");
  load(f, gl.ClearColor, "glClearColor");
  load(f, gl.Clear, "glClear");
  load(f, gl.Disable, "glDisable");
  load(f, gl.Finish, "glFinish");
  load(f, gl.PixelStorei, "glPixelStorei");
  load(f, gl.ReadPixels, "glReadPixels");
  load(f, gl.GenTextures, "glGenTextures");
  load(f, gl.DeleteTextures, "glDeleteTextures");
  load(f, gl.BindTexture, "glBindTexture");
  load(f, gl.ActiveTexture, "glActiveTexture");
  load(f, gl.TexImage2D, "glTexImage2D");
  load(f, gl.TexSubImage2D, "glTexSubImage2D");
  load(f, gl.TexParameteri, "glTexParameteri");
  load(f, gl.CreateShader, "glCreateShader");
  load(f, gl.ShaderSource, "glShaderSource");
  load(f, gl.CompileShader, "glCompileShader");
  load(f, gl.GetShaderiv, "glGetShaderiv");
  load(f, gl.GetShaderInfoLog, "glGetShaderInfoLog");
  load(f, gl.DeleteShader, "glDeleteShader");
  load(f, gl.CreateProgram, "glCreateProgram");
  load(f, gl.AttachShader, "glAttachShader");
  load(f, gl.LinkProgram, "glLinkProgram");
  load(f, gl.GetProgramiv, "glGetProgramiv");
  load(f, gl.GetProgramInfoLog, "glGetProgramInfoLog");
  load(f, gl.DeleteProgram, "glDeleteProgram");
  load(f, gl.UseProgram, "glUseProgram");
  load(f, gl.GetUniformLocation, "glGetUniformLocation");
  load(f, gl.Uniform1i, "glUniform1i");
  load(f, gl.Uniform1f, "glUniform1f");
  load(f, gl.Uniform2f, "glUniform2f");
  load(f, gl.Uniform2i, "glUniform2i");
  load(f, gl.Uniform4f, "glUniform4f");
  load(f, gl.GenVertexArrays, "glGenVertexArrays");
  load(f, gl.BindVertexArray, "glBindVertexArray");
  load(f, gl.DeleteVertexArrays, "glDeleteVertexArrays");
  load(f, gl.DrawArrays, "glDrawArrays");
  load(f, gl.GenFramebuffers, "glGenFramebuffers");
  load(f, gl.BindFramebuffer, "glBindFramebuffer");
  load(f, gl.DeleteFramebuffers, "glDeleteFramebuffers");
  load(f, gl.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
  load(f, gl.CheckFramebufferStatus, "glCheckFramebufferStatus");
  load(f, gl.GenRenderbuffers, "glGenRenderbuffers");
  load(f, gl.BindRenderbuffer, "glBindRenderbuffer");
  load(f, gl.DeleteRenderbuffers, "glDeleteRenderbuffers");
  load(f, gl.RenderbufferStorage, "glRenderbufferStorage");
  return gl;
}

void check_gl(const GlApi& gl, const char* what) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw std::runtime_error(std::string(what) + ": GL error " + code);
}

}  // namespace blast::render
