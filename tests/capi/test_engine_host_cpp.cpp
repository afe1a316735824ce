// plugin/examples/engine_host.cpp end to end on the shipped model: generate
// with run options, in-between, retarget, sample the pose at 60 Hz, export;
// and the SDK's message when the pack is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "c2g2/c2g2.h"
#include "run_command.h"
#include "test_paths.h"

namespace {

c2g2::test::CommandRun run_example(const std::string& pack, const std::string& out) {
  return c2g2::test::run_command(std::string(C2G2_ENGINE_HOST_CPP) + " " + c2g2::test::shell_quote(pack) + " " +
                                 c2g2::test::shell_quote(out) + " 2>&1");
}

TEST(EngineHostCpp, DrivesAWholeTakeThroughTheCppWrapper) {
  const std::string out = c2g2::test::temp_dir("engine_host_cpp");
  const c2g2::test::CommandRun r = run_example(C2G2_DEFAULT_MODEL_DIR, out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("c2g2 0.1.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in-betweened frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("engine frames at 60 Hz"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/engine_host_cpp.glb")) << r.output;
  EXPECT_GT(std::filesystem::file_size(out + "/engine_host_cpp.glb"), 1000u);
}

TEST(EngineHostCpp, ReportsTheSdkErrorAndStatusForABadPack) {
  const c2g2::test::CommandRun r = run_example("/nonexistent/pack", c2g2::test::temp_dir("engine_host_cpp_bad"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/pack"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c2g2_status_string(C2G2_IO)), std::string::npos) << r.output;
}

}  // namespace
