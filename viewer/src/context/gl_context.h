// Where the viewer's OpenGL 3.3 core context comes from: a GLFW window
// (interactive) or OSMesa (headless). The renderer only sees this interface
// and the loaded GL functions, never the windowing system.
#ifndef C2G2_VIEWER_CONTEXT_GL_CONTEXT_H
#define C2G2_VIEWER_CONTEXT_GL_CONTEXT_H

#include <string>

#include "gl/gl_info.h"
#include "gl/gl_proc.h"

namespace c2g2::viewer {

struct FramebufferSize {
  int width = 0;
  int height = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread.
  virtual void make_current() = 0;
  // Pixels of the default framebuffer.
  virtual FramebufferSize framebuffer_size() const = 0;
  // A GL function of the context ("glBindBuffer"), or nullptr.
  virtual GlProc get_proc_address(const char* name) const = 0;
  // Ends a frame: swaps a window's buffers; finishes headless rendering.
  virtual void present() = 0;
  // "GLFW window" or "OSMesa", for messages.
  virtual std::string kind() const = 0;
};

// Makes `context` current, loads the GL functions from it (load_gl_functions)
// and returns what the context is. Throws std::runtime_error naming the
// context kind and what failed.
GlInfo activate_gl_context(GlContext& context);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_CONTEXT_GL_CONTEXT_H
