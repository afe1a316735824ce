// The real window: c2g2-viewer under Xvfb (a virtual X display) opens its
// GLFW window, draws frames with the GLX context and writes a screenshot.
// Skips when xvfb-run is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "render/png_file.h"
#include "viewer_app_test_support.h"

namespace c2g2::viewer {
namespace {

TEST(ViewerWindow, OpensUnderXvfbAndTakesAScreenshot) {
  std::string output;
  if (testing::run_command("command -v xvfb-run", output) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string dir = testing::fresh_dir("window");
  const std::string speech = testing::speech_like_wav(dir, 3.0);
  const std::string shot = dir + "/window.png";
  const int code = testing::run_command(
      std::string("xvfb-run -a -s '-screen 0 1280x800x24' \"") + C2G2_VIEWER_EXE + "\" --threads 1 --model \"" +
          testing::default_model_dir() + "\" --audio \"" + speech + "\" --width 1024 --height 640 --frames 20" +
          " --screenshot \"" + shot + "\"",
      output);
  ASSERT_EQ(code, 0) << output;
  const RgbaImage image = read_png_file(shot);
  EXPECT_EQ(image.width, 1024);
  EXPECT_EQ(image.height, 640);
  // A drawn UI, not a cleared buffer: many distinct colours.
  std::set<uint32_t> colours;
  for (size_t i = 0; i < image.pixel_count(); i += 7) {
    const uint8_t* p = image.pixels.data() + i * 4;
    colours.insert(uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2]);
  }
  EXPECT_GT(colours.size(), 50u) << "the screenshot looks blank";
}

}  // namespace
}  // namespace c2g2::viewer
