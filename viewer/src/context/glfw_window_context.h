// An interactive window with an OpenGL 3.3 core context (GLFW 3.3), for the
// viewer's normal mode; window() feeds ImGui_ImplGlfw_InitForOpenGL.
#ifndef C2G2_VIEWER_CONTEXT_GLFW_WINDOW_CONTEXT_H
#define C2G2_VIEWER_CONTEXT_GLFW_WINDOW_CONTEXT_H

#include <string>

#include "context/gl_context.h"

struct GLFWwindow;

namespace c2g2::viewer {

struct WindowOptions {
  int width = 1280;  // screen coordinates
  int height = 800;
  std::string title = "c2g2-viewer";
  bool visible = true;  // false: a hidden window (tests, screenshots)
  bool vsync = true;    // swap interval 1
};

class GlfwWindowContext final : public GlContext {
 public:
  // Initialises GLFW (shared by every window of the process), opens the
  // window and makes its context current. Throws std::runtime_error with
  // GLFW's own description (e.g. no display, no 3.3 core support).
  explicit GlfwWindowContext(const WindowOptions& options = {});
  ~GlfwWindowContext() override;

  GLFWwindow* window() const { return window_; }
  bool should_close() const;

  void make_current() override;
  FramebufferSize framebuffer_size() const override;
  GlProc get_proc_address(const char* name) const override;
  void present() override;
  std::string kind() const override { return "GLFW window"; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_CONTEXT_GLFW_WINDOW_CONTEXT_H
