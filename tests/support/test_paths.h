// Where tests find ../shared data. Tests that need it call the *_or_skip
// helpers, which GTEST_SKIP() with a clear message when the data is absent.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace c2g2::test {

// C2G2_GOLDEN_DIR / C2G2_ASSETS_DIR from the environment, else the CMake
// options of the same names; empty when that is not a directory.
std::string golden_dir();
std::string assets_dir();

// A fresh empty directory under the build's temp area, removed at exit.
std::string temp_dir(const std::string& tag);

// The model pack the repository ships (models/default, trained by this SDK):
// the model for tests that need a trained pack but do not compare with the
// official numbers.
std::string default_model_dir();

}  // namespace c2g2::test

#define C2G2_GOLDEN_OR_SKIP(var)                                                                 \
  const std::string var = ::c2g2::test::golden_dir();                                            \
  if (var.empty()) GTEST_SKIP() << "golden data not found: set C2G2_GOLDEN_DIR to ../shared/golden"

#define C2G2_ASSETS_OR_SKIP(var)                                                                 \
  const std::string var = ::c2g2::test::assets_dir();                                            \
  if (var.empty()) GTEST_SKIP() << "assets not found: set C2G2_ASSETS_DIR to ../shared/assets"
