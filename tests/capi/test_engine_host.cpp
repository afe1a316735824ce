// plugin/examples/engine_host.c end to end: dlopen libc2g2.so, generate,
// in-between, retarget, sample the pose at 60 Hz, export, on the shipped
// model pack; and engine_host_stream.c, a live stream in a 60 Hz game loop.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_command.h"
#include "test_paths.h"

namespace {

TEST(EngineHost, DrivesAWholeTakeThroughDlopen) {
  const std::string pack = c2g2::test::default_model_dir();
  const std::string out = c2g2::test::temp_dir("engine_host");
  const c2g2::test::CommandRun r = c2g2::test::run_command(
      std::string(C2G2_ENGINE_HOST) + " " + C2G2_CAPI_LIBRARY + " " + c2g2::test::shell_quote(pack) + " " +
      c2g2::test::shell_quote(out) + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("c2g2 0.1.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in-betweened frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("engine frames at 60 Hz"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/engine_host.glb")) << r.output;
  EXPECT_GT(std::filesystem::file_size(out + "/engine_host.glb"), 1000u);
}

TEST(EngineHost, ReportsTheSdkErrorForABadPack) {
  const std::string out = c2g2::test::temp_dir("engine_host_bad");
  const c2g2::test::CommandRun r = c2g2::test::run_command(std::string(C2G2_ENGINE_HOST) + " " + C2G2_CAPI_LIBRARY +
                                                           " /nonexistent/pack " + c2g2::test::shell_quote(out) + " 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/pack"), std::string::npos) << r.output;
}

#ifdef C2G2_ENGINE_HOST_STREAM
TEST(EngineHost, PlaysALiveStreamInAGameLoop) {
  const c2g2::test::CommandRun r = c2g2::test::run_command(
      std::string(C2G2_ENGINE_HOST_STREAM) + " " + C2G2_CAPI_LIBRARY + " " +
      c2g2::test::shell_quote(c2g2::test::default_model_dir()) + " 2 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2.0 s of speech in 20 ms chunks, latency 500 ms"), std::string::npos) << r.output;
  // 2 s of speech at 60 Hz: about 120 reads in all, read or missed.
  const size_t at = r.output.find(" poses read");
  ASSERT_NE(at, std::string::npos) << r.output;
  const long reads = std::stol(r.output.substr(r.output.rfind(", ", at) + 2));
  const size_t joints_at = r.output.find(" poses read at 60 Hz onto ");
  ASSERT_NE(joints_at, std::string::npos) << r.output;
  EXPECT_GT(std::stol(r.output.substr(joints_at + std::string(" poses read at 60 Hz onto ").size())), 20) << r.output;
  const long underruns = std::stol(r.output.substr(r.output.find(" joints, ", joints_at) + std::string(" joints, ").size()));
  EXPECT_GE(reads + underruns, 110) << r.output;
  EXPECT_GT(reads, 60) << r.output;
}

TEST(EngineHost, StreamReportsTheSdkErrorForABadPack) {
  const c2g2::test::CommandRun r = c2g2::test::run_command(std::string(C2G2_ENGINE_HOST_STREAM) + " " +
                                                           C2G2_CAPI_LIBRARY + " /nonexistent/pack 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/pack"), std::string::npos) << r.output;
}
#endif

}  // namespace
