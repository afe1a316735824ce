// The interactive context: a hidden GLFW window with an OpenGL 3.3 core
// context running the same renderer and the ImGui GLFW + OpenGL3 backends.
// Needs an X display (Xvfb in CI: xvfb-run -a ctest -L render); skipped
// without one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "context/glfw_window_context.h"
#include "gl/gl_functions.h"
#include "render/render_target.h"
#include "render/viewport_renderer.h"
#include "test_scenes.h"

namespace c2g2::viewer::testing {
namespace {

bool has_display() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

TEST(GlfwWindow, RendersTheViewportAndAnImGuiFrame) {
  if (!has_display()) GTEST_SKIP() << "no X display (DISPLAY is unset); run under xvfb-run";
  WindowOptions options;
  options.width = 320;
  options.height = 240;
  options.visible = false;
  GlfwWindowContext window(options);
  const GlInfo info = activate_gl_context(window);
  std::cout << "GL_RENDERER: " << info.renderer << "\nGL_VERSION: " << info.version << "\n";
  EXPECT_GE(info.major * 10 + info.minor, 33);
  EXPECT_EQ(window.kind(), "GLFW window");
  EXPECT_GT(window.framebuffer_size().width, 0);
  EXPECT_FALSE(window.should_close());

  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  ViewportRenderer renderer;
  RenderTarget target(64, 64);
  ViewportScene scene;
  scene.layout = ViewportLayout::kStickFigure;
  scene.stick_figure = test_stick_figure(motion.get());
  scene.show_grid = false;
  scene.camera.frame(renderer.scene_bounds(scene), target.aspect());
  renderer.render(scene, target);
  const RgbaImage image = target.read_pixels();
  std::size_t figure_pixels = 0;
  for (std::size_t p = 0; p < image.pixel_count(); ++p) figure_pixels += image.pixels[p * 4 + 1] > 100;  // green bones
  EXPECT_GT(figure_pixels, 20u);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ASSERT_TRUE(ImGui_ImplGlfw_InitForOpenGL(window.window(), false));
  ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
  for (int frame = 0; frame < 2; ++frame) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::Begin("viewport");
    ImGui::Image(target.imgui_texture_id(), ImVec2(64, 64), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::End();
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    window.present();
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

TEST(GlfwWindow, RefusesAbsurdSizes) {
  WindowOptions options;
  options.width = 0;
  EXPECT_THROW(GlfwWindowContext window(options), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer::testing
