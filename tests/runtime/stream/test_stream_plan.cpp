// The stream's plan: defaults, the look-ahead and hop that fit one window
// stride, and every refusal naming its option.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/model_pack_manifest.h"
#include "stream/stream_plan.h"

namespace c2g2 {
namespace {

ModelPackManifest trained_manifest() {
  ModelPackManifest m;
  m.name = "plan-test";
  m.skeleton = "ted_expressive";
  m.mean_dir_vec.assign(126, 0.0f);
  return m;
}

void expect_refused(const StreamOptions& options, const std::string& words) {
  try {
    plan_stream(trained_manifest(), options);
    ADD_FAILURE() << "accepted; expected a refusal naming '" << words << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(StreamPlan, DefaultsLookHalfASecondAheadWithDdim) {
  const StreamPlan plan = plan_stream(trained_manifest(), {});
  EXPECT_EQ(plan.hop_frames, 2);
  EXPECT_EQ(plan.lookahead_samples, 8000);
  EXPECT_DOUBLE_EQ(plan.latency_seconds(), 0.5);
  EXPECT_EQ(plan.window_reach, 2 + kStreamGuessFrames);  // 7.5 frames of speech, then guesses in silence
  EXPECT_EQ(plan.generation.sampler, SamplerKind::kDdim);
  EXPECT_EQ(plan.generation.steps, kDefaultStreamSteps);
  EXPECT_EQ(plan.generation.threads, 1);
  EXPECT_EQ(plan.history_frames, std::llround(kDefaultStreamHistorySeconds * 15));
}

TEST(StreamPlan, HopsOfTwoOrThreeFramesUpToOneSecondAheadResampleAndBlendBriefly) {
  StreamPlan plan = plan_stream(trained_manifest(), {});
  EXPECT_EQ(plan.repaint_passes, kStreamRepaintPasses);
  EXPECT_EQ(plan.blend_frames, kStreamResampledBlendFrames);
  StreamOptions o;
  o.lookahead_seconds = 1.0;
  o.hop_frames = 3;
  EXPECT_EQ(plan_stream(trained_manifest(), o).repaint_passes, kStreamRepaintPasses);
  o.hop_frames = 4;  // resampled, a longer hop's joins would exceed the offline p99
  plan = plan_stream(trained_manifest(), o);
  EXPECT_EQ(plan.repaint_passes, 1);
  EXPECT_EQ(plan.blend_frames, kStreamBlendFrames);
  o.lookahead_seconds = 0;
  o.hop_frames = 1;
  plan = plan_stream(trained_manifest(), o);
  EXPECT_EQ(plan.repaint_passes, 1);
  EXPECT_EQ(plan.blend_frames, kStreamBlendFrames);
  o.lookahead_seconds = 2.0;
  o.hop_frames = 2;
  plan = plan_stream(trained_manifest(), o);
  EXPECT_EQ(plan.repaint_passes, 1);
  EXPECT_EQ(plan.blend_frames, kStreamBlendFrames);
}

TEST(StreamPlan, WindowsReachOverTheLookaheadAndPastTheHopWithinAStride) {
  StreamOptions o;
  o.lookahead_seconds = 0;
  o.hop_frames = 1;
  StreamPlan plan = plan_stream(trained_manifest(), o);
  EXPECT_EQ(plan.window_reach, 1 + kStreamGuessFrames);
  EXPECT_DOUBLE_EQ(plan.latency_seconds(), 1 / 15.0);  // a hop waits for its own frames
  o.lookahead_seconds = 1.0;
  o.hop_frames = 4;
  plan = plan_stream(trained_manifest(), o);
  EXPECT_EQ(plan.window_reach, 15);
  EXPECT_DOUBLE_EQ(plan.latency_seconds(), 1.0);
  o.hop_frames = 30;
  o.lookahead_seconds = 0;
  EXPECT_EQ(plan_stream(trained_manifest(), o).window_reach, 30);
  o.hop_frames = 1;
  o.lookahead_seconds = kMaxStreamLookaheadSeconds;
  EXPECT_EQ(plan_stream(trained_manifest(), o).window_reach, 30);
  o.lookahead_seconds = 2.01;
  expect_refused(o, "lookahead 2.01 s is outside 0 .. 2 s");
}

TEST(StreamPlan, RefusesEachBadOptionByName) {
  StreamOptions o;
  o.hop_frames = 31;
  expect_refused(o, "hop_frames 31 is outside 0 .. 30");
  o = {};
  o.hop_frames = -1;
  expect_refused(o, "hop_frames -1");
  o = {};
  o.lookahead_seconds = -0.1;
  expect_refused(o, "lookahead -0.1 s");
  o.lookahead_seconds = NAN;
  expect_refused(o, "lookahead nan s");
  o = {};
  o.history_seconds = 1;
  expect_refused(o, "history 1 s is outside 3 .. 86400 s");
  o.history_seconds = INFINITY;
  expect_refused(o, "history inf s");
  o = {};
  o.steps = -2;
  expect_refused(o, "steps -2 is negative");
  o = {};
  o.steps = 501;  // more than the pack's 500-step schedule
  expect_refused(o, "501");
  o = {};
  o.ddim_eta = 1.5;
  expect_refused(o, "eta");
  o = {};
  o.threads = -3;
  expect_refused(o, "threads");
}

TEST(StreamPlan, RefusesAPackWithoutATrainedDiffusionStage) {
  ModelPackManifest m = trained_manifest();
  m.provenance = {{"training", {{"vqvae", {{"epochs", 1}}}}}};
  try {
    plan_stream(m, {});
    ADD_FAILURE() << "an untrained diffusion stage was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
  }
}

}  // namespace
}  // namespace c2g2
