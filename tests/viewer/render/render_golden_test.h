// A HeadlessGlTest with a viewport renderer, a 256×256 target and the
// golden-image check used by every scene test.
#ifndef C2G2_TESTS_VIEWER_RENDER_RENDER_GOLDEN_TEST_H
#define C2G2_TESTS_VIEWER_RENDER_RENDER_GOLDEN_TEST_H

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>

#include "golden_image.h"
#include "headless_gl_test.h"
#include "render/render_target.h"
#include "render/viewport_renderer.h"

namespace c2g2::viewer::testing {

// Renders differ slightly between Mesa/LLVM versions and CPUs (edges,
// texture filtering); a wrong pose or camera changes several percent.
constexpr GoldenTolerance kSceneTolerance{16, 0.005};
constexpr int kGoldenSide = 256;

inline std::string golden_path(const std::string& name) {
  return std::string(C2G2_TEST_SOURCE_DIR) + "/tests/viewer/render/golden/" + name + ".png";
}

inline std::string render_output_dir() { return std::string(C2G2_TEST_BINARY_DIR) + "/render_output"; }

class RenderGoldenTest : public HeadlessGlTest {
 protected:
  void SetUp() override {
    HeadlessGlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    renderer_ = std::make_unique<ViewportRenderer>();
    target_ = std::make_unique<RenderTarget>(kGoldenSide, kGoldenSide);
  }

  // A three-quarter view from the front left, framing the whole scene.
  void frame_camera(ViewportScene& scene) const {
    scene.camera.yaw_degrees = 20.0f;
    scene.camera.pitch_degrees = 8.0f;
    scene.camera.frame(renderer_->scene_bounds(scene), target_->aspect());
  }

  RgbaImage render(const ViewportScene& scene) {
    renderer_->render(scene, *target_);
    return target_->read_pixels();
  }

  void expect_matches_golden(const RgbaImage& image, const std::string& name,
                             const GoldenTolerance& tolerance = kSceneTolerance) {
    const GoldenResult result = check_golden(image, golden_path(name), tolerance, render_output_dir(), name);
    std::cout << result.message << " [GL_RENDERER " << info_.renderer << "]\n";
    EXPECT_TRUE(result.passed()) << result.message;
  }

  std::unique_ptr<ViewportRenderer> renderer_;
  std::unique_ptr<RenderTarget> target_;
};

}  // namespace c2g2::viewer::testing

#endif  // C2G2_TESTS_VIEWER_RENDER_RENDER_GOLDEN_TEST_H
