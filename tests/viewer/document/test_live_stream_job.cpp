// Live mode's stream driver on the real default model: 3 s of speech-like
// sound made by the test, fed in 20 ms chunks four times faster than real
// time; the frames, latencies, strokes and the take it leaves; the precision
// asked for; settings the stream refuses; a line abandoned halfway.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "document/live_stream_job.h"
#include "document/motion_data.h"
#include "../viewer_test_data.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kSpeechSeconds = 3.0;
constexpr double kChunkSeconds = double(LiveStreamJob::kChunkSamples) / LiveStreamJob::kSampleRate;

TEST(LatencySummary, GivesTheNewestAndThePercentilesOfWhatWasMeasured) {
  const LatencySummary none = summarize_latencies({});
  EXPECT_EQ(none.frames, 0u);
  EXPECT_TRUE(std::isnan(none.now) && std::isnan(none.p95));
  const LatencySummary s = summarize_latencies({0.5, 0.1, 0.3, 0.2, 0.4});
  EXPECT_EQ(s.frames, 5u);
  EXPECT_DOUBLE_EQ(s.now, 0.4);
  EXPECT_DOUBLE_EQ(s.p50, 0.3);
  EXPECT_DOUBLE_EQ(s.p95, 0.48);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
}

class LiveStreamJobTest : public test::DefaultModelTest {
 protected:
  static std::shared_ptr<const std::vector<float>> speech(double seconds) {
    return std::make_shared<const std::vector<float>>(testing::speech_like_samples(seconds));
  }
  // Polls like the UI does until the line has streamed; checks on the way
  // that speech never arrives before the clock has spoken it.
  static LiveStreamProgress stream_to_the_end(const LiveStreamJob& job) {
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    for (;;) {
      LiveStreamProgress p = job.progress();
      EXPECT_LE(p.received_seconds, p.clock_seconds + 1e-9);
      EXPECT_LE(double(p.frames_ready) / job.fps(), p.received_seconds + 1.0 / job.fps());
      if (p.finished || !p.error.empty() || Clock::now() > deadline) return p;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
};

TEST_F(LiveStreamJobTest, StreamsTheWholeLineAndMeasuresItsLatency) {
  LiveStreamSettings settings;
  settings.speed = 4.0;
  const auto started = Clock::now();
  LiveStreamJob job(model_, speech(kSpeechSeconds), settings);
  EXPECT_NEAR(job.latency_setting_seconds(), 0.5, 1e-9);  // the look-ahead, longer than the hop of 2 frames
  EXPECT_EQ(job.line_frames(), 45);
  const LiveStreamProgress p = stream_to_the_end(job);
  ASSERT_TRUE(p.error.empty()) << p.error;
  ASSERT_TRUE(p.finished);
  // Fed at the clock's pace: the line takes its duration over the speed, at least.
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - started).count(), kSpeechSeconds / settings.speed);

  EXPECT_DOUBLE_EQ(p.received_seconds, kSpeechSeconds);
  EXPECT_EQ(p.frames_ready, job.line_frames());
  ASSERT_EQ(p.latencies.size(), size_t(job.line_frames()));
  for (double latency : p.latencies) {
    EXPECT_TRUE(std::isfinite(latency));
    EXPECT_GE(latency, 0.0);
  }
  // The first frame of each hop waits for the hop and the look-ahead, less
  // the part of a chunk its first sample arrived early with.
  const LatencySummary s = summarize_latencies(p.latencies);
  EXPECT_GE(s.max, job.latency_setting_seconds() - kChunkSeconds);
  EXPECT_GE(s.p95, job.latency_setting_seconds() - kChunkSeconds);
  EXPECT_LE(s.p50, s.p95);

  ASSERT_FALSE(p.strokes.empty()) << "three seconds of syllables and not one gesture stroke";
  for (size_t i = 0; i < p.strokes.size(); ++i) {
    EXPECT_GE(p.strokes[i], 0.0);
    EXPECT_LE(p.strokes[i], kSpeechSeconds);
    if (i > 0) EXPECT_GE(p.strokes[i], p.strokes[i - 1]);
  }
  // The syllables' onsets, as the stream heard them.
  ASSERT_FALSE(p.onsets.empty()) << "three seconds of syllables and not one speech onset";
  for (size_t i = 0; i < p.onsets.size(); ++i) {
    EXPECT_GE(p.onsets[i], 0.0);
    EXPECT_LE(p.onsets[i], kSpeechSeconds);
    if (i > 0) EXPECT_GT(p.onsets[i], p.onsets[i - 1]);
  }

  // The take: the streamed frames, the last held to the document's take length.
  const int64_t take_frames = 64;  // the offline take length of 3 s (34 + 30)
  const MotionHandle motion = job.motion(take_frames);
  const MotionInfo info = motion_info(motion.get());
  EXPECT_EQ(info.frames, take_frames);
  EXPECT_EQ(info.representation, C2G2_REPRESENTATION_UNIT);
  EXPECT_EQ(info.skeleton, "ted_expressive");
  EXPECT_EQ(motion_pose(motion.get(), 10), *job.read_frame(10));
  EXPECT_EQ(motion_pose(motion.get(), take_frames - 1), *job.read_frame(job.line_frames() - 1));
  EXPECT_NE(motion_pose(motion.get(), 10), motion_pose(motion.get(), 30));
  EXPECT_THROW(job.motion(job.line_frames() - 1), std::runtime_error);
  // One frame as a motion of its own, for the viewport.
  const MotionHandle frame = job.frame_motion(20);
  ASSERT_TRUE(frame);
  EXPECT_EQ(motion_info(frame.get()).frames, 1);
  EXPECT_EQ(motion_pose(frame.get(), 0), *job.read_frame(20));
}

TEST_F(LiveStreamJobTest, FramesAreNotReadyBeforeTheStreamComputedThem) {
  LiveStreamSettings settings;
  settings.speed = 4.0;
  const LiveStreamJob job(model_, speech(kSpeechSeconds), settings);
  EXPECT_FALSE(job.read_frame(job.line_frames() - 1).has_value());
  EXPECT_FALSE(job.frame_motion(job.line_frames() - 1));
  EXPECT_THROW(job.motion(64), std::runtime_error);  // not finished yet
}

TEST_F(LiveStreamJobTest, StreamsInThePrecisionAskedForWhereThisMachineHasIt) {
  // A stream depends only on the speech, its options and the seed, so the
  // same line in bf16 streams other poses exactly when bf16 runs here.
  int32_t bf16_runs = C2G2_PRECISION_FP32;
  ASSERT_EQ(c2g2_kernel_precision(C2G2_PRECISION_BF16, &bf16_runs), C2G2_OK);
  LiveStreamSettings settings;
  settings.speed = 4.0;
  std::vector<std::vector<float>> streamed;
  for (const Precision precision : {Precision::kFp32, Precision::kBf16}) {
    settings.precision = precision;
    LiveStreamJob job(model_, speech(2.0), settings);
    const LiveStreamProgress p = stream_to_the_end(job);
    ASSERT_TRUE(p.finished) << p.error;
    streamed.push_back(motion_dirs(job.motion(job.line_frames()).get()));
  }
  EXPECT_EQ(streamed[0] != streamed[1], bf16_runs == C2G2_PRECISION_BF16)
      << "bf16 " << (bf16_runs == C2G2_PRECISION_BF16 ? "runs" : "does not run") << " on this machine";
}

TEST_F(LiveStreamJobTest, SettingsTheStreamRefusesAreAClearError) {
  LiveStreamSettings settings;
  settings.steps = 1000000;  // more than the model's schedule has
  try {
    LiveStreamJob job(model_, speech(1.0), settings);
    FAIL() << "a million steps per hop were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("live mode"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LiveStreamJob(model_, std::make_shared<const std::vector<float>>(), LiveStreamSettings()),
               std::runtime_error);
  EXPECT_THROW(LiveStreamJob(nullptr, speech(1.0), LiveStreamSettings()), std::runtime_error);
  settings = LiveStreamSettings();
  settings.speed = 0.0;
  EXPECT_THROW(LiveStreamJob(model_, speech(1.0), settings), std::runtime_error);
}

TEST_F(LiveStreamJobTest, ALineAbandonedHalfwayStopsAtOnce) {
  auto job = std::make_unique<LiveStreamJob>(model_, speech(10.0), LiveStreamSettings());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const LiveStreamProgress p = job->progress();
  EXPECT_FALSE(p.finished);
  EXPECT_GT(p.received_seconds, 0.0);
  EXPECT_LT(p.received_seconds, 1.0);  // real time: about 0.3 s spoken
  const auto before = Clock::now();
  job.reset();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - before).count(), 1.0);
}

}  // namespace
}  // namespace c2g2::viewer
