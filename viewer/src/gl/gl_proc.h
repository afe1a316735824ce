// The type of a GL function pointer as get-proc-address functions return it
// (glfwGetProcAddress, OSMesaGetProcAddress). Free of GL headers, so code
// that must include a system GL header (<GL/osmesa.h>) can use it.
#ifndef C2G2_VIEWER_GL_GL_PROC_H
#define C2G2_VIEWER_GL_GL_PROC_H

#include <functional>

namespace c2g2::viewer {

using GlProc = void (*)();
// Returns the function of that name ("glBindBuffer"), or nullptr.
using GetProc = std::function<GlProc(const char* name)>;

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_GL_GL_PROC_H
