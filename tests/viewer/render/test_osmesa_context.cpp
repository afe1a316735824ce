// The headless context and the render target: a real OpenGL 3.3 core
// context, FBO read-back the right way up.
#include <gtest/gtest.h>

#include "context/osmesa_context.h"
#include "gl/gl_functions.h"
#include "headless_gl_test.h"
#include "render/render_target.h"

namespace c2g2::viewer::testing {
namespace {

using OsmesaContextTest = HeadlessGlTest;

TEST_F(OsmesaContextTest, GivesAnOpenGl33CoreContext) {
  EXPECT_FALSE(info_.renderer.empty());
  EXPECT_GE(info_.major * 10 + info_.minor, 33) << info_.version;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << profile;
  EXPECT_EQ(context_->kind(), "OSMesa");
  EXPECT_EQ(context_->framebuffer_size().width, 64);
}

TEST_F(OsmesaContextTest, ResizesItsFramebuffer) {
  context_->resize(100, 30);
  EXPECT_EQ(context_->framebuffer_size().width, 100);
  EXPECT_EQ(context_->framebuffer_size().height, 30);
  EXPECT_THROW(context_->resize(0, 30), std::runtime_error);
  EXPECT_THROW(OsmesaContext(OsmesaContext::kMaxSize + 1, 1), std::runtime_error);
}

TEST_F(OsmesaContextTest, RenderTargetReadsBackTopRowFirst) {
  RenderTarget target(8, 6);
  target.bind();
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // GL's bottom two rows red: they must come back as the image's last rows.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 8, 2);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const RgbaImage image = target.read_pixels();
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 6);
  for (int y = 0; y < 6; ++y) {
    const std::uint8_t* p = image.pixel(3, y);
    const bool red = y >= 4;
    EXPECT_EQ(p[0], red ? 255 : 0) << "row " << y;
    EXPECT_EQ(p[2], red ? 0 : 255) << "row " << y;
    EXPECT_EQ(p[3], 255);
  }
}

TEST_F(OsmesaContextTest, RenderTargetResizesAndRefusesBadSizes) {
  RenderTarget target(16, 16);
  target.resize(40, 20);
  EXPECT_EQ(target.width(), 40);
  EXPECT_EQ(target.read_pixels().height, 20);
  EXPECT_NE(target.imgui_texture_id(), nullptr);
  EXPECT_THROW(target.resize(-1, 5), std::runtime_error);
  EXPECT_THROW(RenderTarget(0, 0), std::runtime_error);
  EXPECT_EQ(target.width(), 40);
}

TEST(OsmesaContextLibrary, AMissingLibraryIsNamedInTheError) {
  try {
    OsmesaContext context(8, 8, "libOSMesa-does-not-exist.so.8");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("libOSMesa-does-not-exist.so.8"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(OsmesaContext::library_available("libOSMesa-does-not-exist.so.8"));
}

}  // namespace
}  // namespace c2g2::viewer::testing
