// One Dear ImGui frame (a window with text, a button and a render target
// shown with ImGui::Image) drawn by the OpenGL3 backend compiled against our
// loader, on OSMesa: the UI renders headless.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "gl/gl_functions.h"
#include "render_golden_test.h"

namespace c2g2::viewer::testing {
namespace {

class ImGuiHeadless : public RenderGoldenTest {
 protected:
  void SetUp() override {
    RenderGoldenTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini next to the test
    io.DisplaySize = ImVec2(static_cast<float>(kGoldenSide), static_cast<float>(kGoldenSide));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::StyleColorsDark();
    ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    backend_ready_ = true;
  }

  void TearDown() override {
    if (backend_ready_) ImGui_ImplOpenGL3_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  }

  bool backend_ready_ = false;
};

// A small texture, blue on top and orange below, to check ImGui::Image shows
// a render target upright with the documented UVs.
void paint_two_bands(RenderTarget& viewport) {
  viewport.bind();
  glClearColor(0.9f, 0.5f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, viewport.height() / 2, viewport.width(), viewport.height() - viewport.height() / 2);  // GL's top half
  glClearColor(0.1f, 0.3f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

TEST_F(ImGuiHeadless, WindowWithTextButtonAndViewportImage) {
  RenderTarget viewport(64, 48);
  paint_two_bands(viewport);
  bool clicked = false;
  // Auto-sized windows take a frame to measure themselves: draw three.
  for (int frame = 0; frame < 3; ++frame) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(16, 16));
    ImGui::SetNextWindowSize(ImVec2(224, 200));
    ImGui::Begin("c2g2 viewer", nullptr, ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("Headless ImGui on OSMesa");
    clicked |= ImGui::Button("Generate");
    ImGui::Image(viewport.imgui_texture_id(), ImVec2(64, 48), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::End();
    ImGui::Render();
  }
  EXPECT_FALSE(clicked);
  target_->bind();
  glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  const RgbaImage image = target_->read_pixels();
  expect_matches_golden(image, "imgui_frame", {16, 0.002});
}

}  // namespace
}  // namespace c2g2::viewer::testing
