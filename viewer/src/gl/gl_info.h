// What the current context is (for logs and golden-image test output, whose
// results depend on the rasterizer), and GL error checks that name the step.
#ifndef C2G2_VIEWER_GL_GL_INFO_H
#define C2G2_VIEWER_GL_GL_INFO_H

#include <string>

namespace c2g2::viewer {

struct GlInfo {
  std::string vendor;
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string shading_language_version;
  int major = 0;
  int minor = 0;
};

// Needs loaded functions and a current context. Throws std::runtime_error
// when the context is older than OpenGL 3.3.
GlInfo query_gl_info();

// "renderer | version", for one log line.
std::string describe(const GlInfo& info);

// Throws std::runtime_error("<what>: GL error 0x0502 (GL_INVALID_OPERATION)")
// when GL has recorded errors; clears them all.
void throw_on_gl_error(const char* what);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_GL_GL_INFO_H
