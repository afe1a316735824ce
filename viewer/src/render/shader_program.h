// A linked GLSL program (internal to the renderer).
#ifndef C2G2_VIEWER_RENDER_SHADER_PROGRAM_H
#define C2G2_VIEWER_RENDER_SHADER_PROGRAM_H

#include <string>

#include "gl/gl_functions.h"

namespace c2g2::viewer {

class ShaderProgram {
 public:
  // Throws std::runtime_error with `label` and the compiler's or linker's log.
  ShaderProgram(const std::string& label, const std::string& vertex_source, const std::string& fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  // -1 when the program has no such (active) uniform.
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_SHADER_PROGRAM_H
