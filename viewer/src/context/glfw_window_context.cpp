#define GLFW_INCLUDE_NONE
#include "context/glfw_window_context.h"

#include <GLFW/glfw3.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace c2g2::viewer {

namespace {

// GLFW reports errors through one process-wide callback; keep the last
// description of each thread so exceptions can quote it.
thread_local std::string last_glfw_error;

void record_glfw_error(int code, const char* description) {
  last_glfw_error = std::string(description ? description : "unknown error") + " (GLFW error " +
                    std::to_string(code) + ")";
}

std::string take_glfw_error() {
  std::string message = last_glfw_error.empty() ? "no reason given" : last_glfw_error;
  last_glfw_error.clear();
  return message;
}

// glfwInit / glfwTerminate are process-wide: the first window initialises
// GLFW and the last one closed terminates it.
std::mutex glfw_users_mutex;
int glfw_users = 0;

void acquire_glfw() {
  std::lock_guard<std::mutex> lock(glfw_users_mutex);
  if (glfw_users == 0) {
    glfwSetErrorCallback(record_glfw_error);
    if (glfwInit() != GLFW_TRUE) throw std::runtime_error("GLFW: glfwInit failed: " + take_glfw_error());
  }
  ++glfw_users;
}

void release_glfw() {
  std::lock_guard<std::mutex> lock(glfw_users_mutex);
  if (--glfw_users == 0) glfwTerminate();
}

}  // namespace

GlfwWindowContext::GlfwWindowContext(const WindowOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384) {
    throw std::runtime_error("GLFW: window size " + std::to_string(options.width) + "x" +
                             std::to_string(options.height) + " is outside 1..16384");
  }
  acquire_glfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // required on macOS, harmless elsewhere
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    std::string reason = take_glfw_error();
    release_glfw();
    throw std::runtime_error("GLFW: cannot open a " + std::to_string(options.width) + "x" +
                             std::to_string(options.height) + " window with an OpenGL 3.3 core context: " + reason);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.vsync ? 1 : 0);
}

GlfwWindowContext::~GlfwWindowContext() {
  glfwDestroyWindow(window_);
  release_glfw();
}

bool GlfwWindowContext::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void GlfwWindowContext::make_current() { glfwMakeContextCurrent(window_); }

FramebufferSize GlfwWindowContext::framebuffer_size() const {
  FramebufferSize size;
  glfwGetFramebufferSize(window_, &size.width, &size.height);
  return size;
}

GlProc GlfwWindowContext::get_proc_address(const char* name) const { return glfwGetProcAddress(name); }

void GlfwWindowContext::present() { glfwSwapBuffers(window_); }

}  // namespace c2g2::viewer
