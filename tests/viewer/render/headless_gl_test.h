// A GoogleTest fixture with a current OSMesa OpenGL 3.3 core context. Skips
// (with the reason) only when libOSMesa is not installed; any other failure
// to create the context fails the test. Records GL_RENDERER / GL_VERSION,
// which the golden images depend on.
#ifndef C2G2_TESTS_VIEWER_RENDER_HEADLESS_GL_TEST_H
#define C2G2_TESTS_VIEWER_RENDER_HEADLESS_GL_TEST_H

#include <gtest/gtest.h>

#include <iostream>
#include <memory>

#include "context/gl_context.h"
#include "context/osmesa_context.h"

namespace c2g2::viewer::testing {

class HeadlessGlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!OsmesaContext::library_available()) {
      GTEST_SKIP() << OsmesaContext::kDefaultLibrary << " cannot be loaded (install libosmesa6)";
    }
    context_ = std::make_unique<OsmesaContext>(64, 64);
    info_ = activate_gl_context(*context_);
    std::cout << "GL_RENDERER: " << info_.renderer << "\nGL_VERSION: " << info_.version << "\n";
    RecordProperty("GL_RENDERER", info_.renderer);
    RecordProperty("GL_VERSION", info_.version);
  }

  std::unique_ptr<OsmesaContext> context_;
  GlInfo info_;
};

}  // namespace c2g2::viewer::testing

#endif  // C2G2_TESTS_VIEWER_RENDER_HEADLESS_GL_TEST_H
