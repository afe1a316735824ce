#include "app/ui_frames.h"

#include "gl/gl_functions.h"  // before any header that may include GL

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

#include "app/viewer_ui.h"
#include "context/gl_context.h"
#include "context/glfw_window_context.h"
#include "render/png_file.h"
#include "render/render_target.h"

namespace c2g2::viewer {
namespace {

constexpr const char* kGlslVersion = "#version 330 core";

void clear_to_window_background() {
  glClearColor(0.09f, 0.09f, 0.10f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// The GLFW platform backend for one window's lifetime.
struct GlfwPlatform {
  explicit GlfwPlatform(GLFWwindow* window) {
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) throw std::runtime_error("ImGui's GLFW backend failed to start");
  }
  ~GlfwPlatform() { ImGui_ImplGlfw_Shutdown(); }
};

}  // namespace

ImguiSession::ImguiSession() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
  ImGui::StyleColorsDark();
  if (!ImGui_ImplOpenGL3_Init(kGlslVersion)) {
    ImGui::DestroyContext();
    throw std::runtime_error("ImGui's OpenGL3 backend failed to start");
  }
}

ImguiSession::~ImguiSession() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void run_window(ViewerController& controller, const WindowRun& run) {
  WindowOptions options;
  options.width = run.width;
  options.height = run.height;
  GlfwWindowContext window(options);
  activate_gl_context(window);
  ImguiSession imgui;
  GlfwPlatform platform(window.window());
  ViewerUi ui(controller);
  for (int64_t frame = 1; !window.should_close() && !ui.quit_requested(); ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui.draw();
    ImGui::Render();
    const FramebufferSize size = window.framebuffer_size();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.width, size.height);
    clear_to_window_background();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const bool last = run.max_frames > 0 && frame >= run.max_frames;
    if (last && !run.screenshot_path.empty())
      write_png_file(run.screenshot_path, read_framebuffer_pixels(0, size.width, size.height));
    window.present();
    if (last) break;
  }
}

struct HeadlessUi::State {
  explicit State(ViewerController& controller) : ui(controller) {}
  ViewerUi ui;
  std::unique_ptr<RenderTarget> target;
};

HeadlessUi::HeadlessUi(ViewerController& controller) : state_(std::make_unique<State>(controller)) {}

HeadlessUi::~HeadlessUi() = default;

RgbaImage HeadlessUi::render(int width, int height, int frames) {
  if (!state_->target)
    state_->target = std::make_unique<RenderTarget>(width, height);
  else
    state_->target->resize(width, height);
  ImGuiIO& io = ImGui::GetIO();
  for (int i = 0; i < std::max(1, frames); ++i) {
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    state_->ui.draw();
    ImGui::Render();
    state_->target->bind();
    clear_to_window_background();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return state_->target->read_pixels();
}

}  // namespace c2g2::viewer
