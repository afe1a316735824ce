#include "gl/gl_info.h"

#include <cstdio>
#include <stdexcept>

#include "gl/gl_functions.h"

namespace c2g2::viewer {

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "";
}

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown";
  }
}

}  // namespace

GlInfo query_gl_info() {
  if (!gl_functions_loaded()) throw std::runtime_error("query_gl_info: OpenGL functions are not loaded");
  GlInfo info;
  info.vendor = gl_string(GL_VENDOR);
  info.renderer = gl_string(GL_RENDERER);
  info.version = gl_string(GL_VERSION);
  info.shading_language_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  if (info.major * 10 + info.minor < 33) {
    throw std::runtime_error("OpenGL 3.3 core is required, the context is '" + info.version + "' on '" +
                             info.renderer + "'");
  }
  return info;
}

std::string describe(const GlInfo& info) { return info.renderer + " | " + info.version; }

void throw_on_gl_error(const char* what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // GL keeps one flag per error kind: drain them so the next check starts clean.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", first);
  throw std::runtime_error(std::string(what) + ": GL error " + code + " (" + gl_error_name(first) + ")");
}

}  // namespace c2g2::viewer
