// Live streams through the C ABI, as an engine uses them: speech pushed from
// an audio thread in 20 ms int16 chunks, poses read on a game thread at
// 60 Hz, hops on the stream's worker or the host's thread; the options
// struct (older sizes, bad values), bad chunks, reads of the future,
// real-length output from a speaker reference (and its bad input), and
// destruction while the worker runs. The soak (label slow) runs 4 streams on
// 4 threads on one model for C2G2_STREAM_SOAK_SECONDS (default 60).
#include <gtest/gtest.h>

#include <cstdint>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "c2g2/c2g2.h"
#include "test_data.h"
#include "test_paths.h"

namespace {

#define ASSERT_C2G2_OK(call) ASSERT_EQ((call), C2G2_OK) << c2g2_last_error_message()

// `seconds` of a voiced, syllable-like signal as 48 kHz stereo int16.
std::vector<int16_t> stereo_speech(double seconds) {
  std::vector<int16_t> s(size_t(seconds * 48000) * 2);
  for (size_t i = 0; i < s.size() / 2; ++i) {
    const double t = double(i) / 48000;
    const double v = 0.3 * (0.5 - 0.5 * std::cos(2 * M_PI * 4.0 * t)) * std::sin(2 * M_PI * (150 + 30 * std::sin(t)) * t);
    s[2 * i] = s[2 * i + 1] = int16_t(std::lround(v * 32767));
  }
  return s;
}

class CApiStream : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ASSERT_C2G2_OK(c2g2_model_load_from_file(C2G2_DEFAULT_MODEL_DIR, &model_)); }
  static void TearDownTestSuite() {
    c2g2_model_destroy(model_);
    model_ = nullptr;
  }
  static c2g2_stream_options fast(int32_t worker) {
    c2g2_stream_options o;
    c2g2_stream_options_init(&o);
    o.steps = 3;
    o.worker_thread = worker;
    return o;
  }
  static c2g2_model* model_;
};
c2g2_model* CApiStream::model_ = nullptr;

// An engine's frame loop: the audio thread pushes 20 ms chunks at twice
// real time, the game thread reads the pose of each 60 Hz tick of the speech
// (waiting where it is not ready yet) until the end of the speech, then the
// stream must be finished. Returns the poses read.
int64_t play(c2g2_stream* stream, const std::vector<int16_t>& speech, int32_t pose_dim, std::string& problem) {
  const double seconds = double(speech.size() / 2) / 48000;
  std::thread audio([&] {
    const int64_t chunk = 960;  // 20 ms at 48 kHz
    for (int64_t at = 0; at < int64_t(speech.size() / 2); at += chunk) {
      const int64_t n = std::min<int64_t>(chunk, int64_t(speech.size() / 2) - at);
      if (c2g2_stream_push_int16(stream, speech.data() + 2 * at, n, 2, 48000) != C2G2_OK)
        problem = std::string("push: ") + c2g2_last_error_message();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (c2g2_stream_end_speech(stream) != C2G2_OK) problem = std::string("end: ") + c2g2_last_error_message();
  });
  std::vector<float> pose(static_cast<size_t>(pose_dim));
  int64_t reads = 0;
  for (int64_t tick = 0; double(tick) / 60 <= seconds && problem.empty();) {
    size_t written = 0;
    const c2g2_status status = c2g2_stream_read_time(stream, double(tick) / 60, pose.data(), pose.size(), &written);
    if (status == C2G2_OK) {
      ++reads;
      ++tick;
      for (float v : pose)
        if (!std::isfinite(v)) problem = "a non-finite pose value";
    } else if (status == C2G2_NOT_READY) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // an underrun: ask again
    } else {
      problem = std::string("read: ") + c2g2_last_error_message();
    }
  }
  audio.join();
  int32_t finished = 0;
  if (problem.empty() && (c2g2_stream_finished(stream, &finished) != C2G2_OK || !finished))
    problem = "the stream did not finish the line";
  return reads;
}

TEST_F(CApiStream, AnEngineLoopWithTheStreamsWorker) {
  const c2g2_stream_options o = fast(1);
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  int32_t pose_dim = 0;
  ASSERT_C2G2_OK(c2g2_model_pose_dim(model_, &pose_dim));
  std::string problem;
  const int64_t reads = play(stream, stereo_speech(3.0), pose_dim, problem);
  EXPECT_EQ(problem, "");
  EXPECT_EQ(reads, 181);  // every 60 Hz tick of 3 s
  int64_t frames = 0;
  ASSERT_C2G2_OK(c2g2_stream_frames_ready(stream, &frames));
  EXPECT_EQ(frames, 45);
  // Pushing more before a reset is refused; after it, a new line starts at frame 0.
  int16_t zero[2] = {0, 0};
  EXPECT_EQ(c2g2_stream_push_int16(stream, zero, 1, 2, 48000), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("after its end"), std::string::npos);
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_frames_ready(stream, &frames));
  EXPECT_EQ(frames, 0);
  c2g2_stream_destroy(stream);
}

TEST_F(CApiStream, TheHostsThreadComputesTheSameMotionAsTheWorker) {
  const std::vector<int16_t> speech = stereo_speech(2.5);
  std::vector<std::vector<float>> motions;
  for (int32_t worker : {0, 1}) {
    const c2g2_stream_options o = fast(worker);
    c2g2_stream* stream = nullptr;
    ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
    std::atomic<int64_t> reported{0};
    ASSERT_C2G2_OK(c2g2_stream_set_ready_callback(
        stream, [](int64_t frames, void* user) { static_cast<std::atomic<int64_t>*>(user)->store(frames); }, &reported));
    for (size_t at = 0; at < speech.size() / 2; at += 960) {
      ASSERT_C2G2_OK(c2g2_stream_push_int16(stream, speech.data() + 2 * at,
                                            int64_t(std::min<size_t>(960, speech.size() / 2 - at)), 2, 48000));
      if (!worker) ASSERT_C2G2_OK(c2g2_stream_process(stream, nullptr));
    }
    ASSERT_C2G2_OK(c2g2_stream_end_speech(stream));
    int32_t finished = 0;
    int64_t frames = 0;
    while (!finished) {
      if (!worker) ASSERT_C2G2_OK(c2g2_stream_process(stream, &frames));
      ASSERT_C2G2_OK(c2g2_stream_finished(stream, &finished));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_C2G2_OK(c2g2_stream_frames_ready(stream, &frames));
    EXPECT_EQ(reported.load(), frames);
    if (worker) EXPECT_EQ(c2g2_stream_process(stream, &frames), C2G2_INVALID_ARGUMENT);
    std::vector<float> all;
    for (int64_t f = 0; f < frames; ++f) {
      size_t written = 0;
      ASSERT_C2G2_OK(c2g2_stream_read_frame(stream, f, nullptr, 0, &written));
      std::vector<float> pose(written);
      ASSERT_C2G2_OK(c2g2_stream_read_frame(stream, f, pose.data(), pose.size(), &written));
      all.insert(all.end(), pose.begin(), pose.end());
    }
    motions.push_back(all);
    c2g2_stream_destroy(stream);
  }
  EXPECT_EQ(motions[0], motions[1]);
}

TEST_F(CApiStream, OptionsAreCheckedOnceAndOlderStructSizesWork) {
  ASSERT_C2G2_OK(C2G2_CHECK_ABI());
  c2g2_stream_options o = fast(0);
  o.lookahead_seconds = 2.5;
  c2g2_stream* stream = nullptr;
  EXPECT_EQ(c2g2_stream_create(model_, &o, &stream), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("lookahead 2.5 s is outside 0 .. 2 s"), std::string::npos)
      << c2g2_last_error_message();
  EXPECT_EQ(stream, nullptr);
  o = fast(0);
  o.ddim_eta = NAN;
  EXPECT_EQ(c2g2_stream_create(model_, &o, &stream), C2G2_INVALID_ARGUMENT);
  o = fast(0);
  o.device = 5;
  EXPECT_EQ(c2g2_stream_create(model_, &o, &stream), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("options->device"), std::string::npos);
  // A GPU where libtorch has CUDA; otherwise refused at creation, saying why.
  o.device = C2G2_DEVICE_CUDA;
  if (c2g2_stream_create(model_, &o, &stream) == C2G2_OK)
    c2g2_stream_destroy(stream);
  else
    EXPECT_NE(std::string(c2g2_last_error_message()).find("CUDA is not available"), std::string::npos)
        << c2g2_last_error_message();
  stream = nullptr;
  o = fast(0);
  o.struct_size = sizeof o + 8;
  EXPECT_EQ(c2g2_stream_create(model_, &o, &stream), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("newer than the library"), std::string::npos);
  // A program that knew only the first fields: the rest take their defaults.
  o = fast(0);
  o.hop_frames = 3;
  o.struct_size = offsetof(c2g2_stream_options, threads);
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  double latency = 0;
  ASSERT_C2G2_OK(c2g2_stream_latency_seconds(stream, &latency));
  EXPECT_DOUBLE_EQ(latency, 0.5);  // the default look-ahead; the hop of 3 frames is shorter
  c2g2_stream_destroy(stream);
  ASSERT_C2G2_OK(c2g2_stream_create(model_, nullptr, &stream));
  ASSERT_C2G2_OK(c2g2_stream_latency_seconds(stream, &latency));
  EXPECT_DOUBLE_EQ(latency, 0.5);
  // Play a frame and the measured compute behind the latency.
  double delay = 0;
  ASSERT_C2G2_OK(c2g2_stream_playback_delay_seconds(stream, &delay));
  EXPECT_GT(delay, latency + 1.0 / 15);
  EXPECT_LT(delay, latency + 1.0 / 15 + 10.0);
  EXPECT_EQ(c2g2_stream_playback_delay_seconds(stream, nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_playback_delay_seconds(nullptr, &delay), C2G2_INVALID_ARGUMENT);
  c2g2_stream_destroy(stream);
}

TEST_F(CApiStream, BadChunksAndReadsOfTheFutureAreRefusedAndTheStreamGoesOn) {
  const c2g2_stream_options o = fast(0);
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  std::vector<float> chunk(1600, 0.1f);
  ASSERT_C2G2_OK(c2g2_stream_push_float(stream, chunk.data(), 1600, 1, 16000));
  chunk[700] = NAN;
  EXPECT_EQ(c2g2_stream_push_float(stream, chunk.data(), 1600, 1, 16000), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("is NaN"), std::string::npos);
  EXPECT_EQ(c2g2_stream_push_float(stream, chunk.data(), 10, 1, 44100), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_push_float(stream, nullptr, 10, 1, 16000), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_push_float(stream, chunk.data(), 0, 1, 16000), C2G2_OK);
  EXPECT_EQ(c2g2_stream_push_float(nullptr, chunk.data(), 1, 1, 16000), C2G2_INVALID_ARGUMENT);
  float pose[126];
  size_t written = 0;
  EXPECT_EQ(c2g2_stream_read_frame(stream, 0, pose, 126, &written), C2G2_NOT_READY);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("frame 0 is not ready yet"), std::string::npos);
  EXPECT_EQ(c2g2_stream_read_time(stream, 100.0, pose, 126, &written), C2G2_NOT_READY);
  EXPECT_STREQ(c2g2_status_string(C2G2_NOT_READY), "not ready");
  ASSERT_C2G2_OK(c2g2_stream_end_speech(stream));
  int64_t frames = 0;
  ASSERT_C2G2_OK(c2g2_stream_process(stream, &frames));
  EXPECT_EQ(frames, 2);  // 0.1 s of speech
  EXPECT_EQ(c2g2_stream_read_frame(stream, 0, pose, 10, &written), C2G2_INVALID_ARGUMENT);  // capacity
  ASSERT_C2G2_OK(c2g2_stream_read_frame(stream, 0, pose, 126, &written));
  EXPECT_EQ(written, 126u);
  c2g2_stream_destroy(stream);
  c2g2_stream_destroy(nullptr);
}

// Every frame of a finished host-driven stream.
std::vector<float> all_frames(c2g2_stream* stream) {
  int64_t frames = 0;
  EXPECT_EQ(c2g2_stream_frames_ready(stream, &frames), C2G2_OK);
  std::vector<float> out(size_t(frames) * 126);
  size_t written = 0;
  for (int64_t f = 0; f < frames; ++f)
    EXPECT_EQ(c2g2_stream_read_frame(stream, f, out.data() + f * 126, 126, &written), C2G2_OK);
  return out;
}

TEST_F(CApiStream, SeveralStreamsProcessedInOneCallGiveTheMotionEachGivesAlone) {
  const std::vector<int16_t> speech = stereo_speech(1.5);
  const int64_t frames = int64_t(speech.size() / 2);
  c2g2_stream_options o = fast(0);
  c2g2_stream *a = nullptr, *b = nullptr, *alone = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &a));
  o.seed = 3;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &b));
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &alone));
  c2g2_stream* const both[] = {a, b};
  int64_t hops = 0, total = 0;
  for (int64_t at = 0; at < frames; at += 960) {
    const int64_t n = std::min<int64_t>(960, frames - at);
    ASSERT_C2G2_OK(c2g2_stream_push_int16(a, speech.data() + 2 * at, n, 2, 48000));
    ASSERT_C2G2_OK(c2g2_stream_push_int16(b, speech.data() + 2 * at, n, 2, 48000));
    ASSERT_C2G2_OK(c2g2_stream_push_int16(alone, speech.data() + 2 * at, n, 2, 48000));
    ASSERT_C2G2_OK(c2g2_streams_process(both, 2, &hops));
    total += hops;
  }
  ASSERT_C2G2_OK(c2g2_stream_end_speech(a));
  ASSERT_C2G2_OK(c2g2_stream_end_speech(b));
  ASSERT_C2G2_OK(c2g2_stream_end_speech(alone));
  ASSERT_C2G2_OK(c2g2_streams_process(both, 2, &hops));
  total += hops;
  ASSERT_C2G2_OK(c2g2_stream_process(alone, nullptr));
  int32_t finished = 0;
  ASSERT_C2G2_OK(c2g2_stream_finished(b, &finished));
  EXPECT_EQ(finished, 1);
  EXPECT_EQ(all_frames(b), all_frames(alone));  // seed 3, alone or beside another stream
  EXPECT_NE(all_frames(a), all_frames(b));
  EXPECT_GT(total, 0);
  ASSERT_C2G2_OK(c2g2_streams_process(nullptr, 0, nullptr));  // nothing to do

  c2g2_stream* const twice[] = {a, a};
  EXPECT_EQ(c2g2_streams_process(twice, 2, nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("listed twice"), std::string::npos);
  c2g2_stream* const with_null[] = {a, nullptr};
  EXPECT_EQ(c2g2_streams_process(with_null, 2, nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_streams_process(nullptr, 2, nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_streams_process(both, size_t(1) << 40, nullptr), C2G2_INVALID_ARGUMENT);
  c2g2_stream_destroy(a);
  c2g2_stream_destroy(b);
  c2g2_stream_destroy(alone);
}

TEST_F(CApiStream, KeyframesFromAPoseOrAGestureClip) {
  const c2g2_stream_options o = fast(0);
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  std::vector<float> pose;
  for (int b = 0; b < 42; ++b) pose.insert(pose.end(), {0.0f, 0.6f, 0.8f});
  c2g2_motion* clip = nullptr;
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, 1, pose.data(), pose.size(), &clip));
  ASSERT_C2G2_OK(c2g2_stream_insert_keyframe(stream, 1.0, pose.data(), pose.size()));        // frame 15
  ASSERT_C2G2_OK(c2g2_stream_insert_keyframe_from_motion(stream, 2.0, clip, 0));             // frame 30
  EXPECT_EQ(c2g2_stream_insert_keyframe_from_motion(stream, 2.0, clip, 1), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_insert_keyframe(stream, NAN, pose.data(), pose.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_insert_keyframe(stream, 1.0, pose.data(), 10), C2G2_INVALID_ARGUMENT);
  const std::vector<int16_t> speech = stereo_speech(2.5);
  ASSERT_C2G2_OK(c2g2_stream_push_int16(stream, speech.data(), int64_t(speech.size() / 2), 2, 48000));
  ASSERT_C2G2_OK(c2g2_stream_end_speech(stream));
  ASSERT_C2G2_OK(c2g2_stream_process(stream, nullptr));
  for (int64_t frame : {15, 30}) {
    float got[126];
    size_t written = 0;
    ASSERT_C2G2_OK(c2g2_stream_read_frame(stream, frame, got, 126, &written));
    for (size_t k = 0; k < 126; ++k) EXPECT_NEAR(got[k], pose[k], 1e-6) << "frame " << frame;
  }
  EXPECT_EQ(c2g2_stream_insert_keyframe(stream, 1.0, pose.data(), pose.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("already given out"), std::string::npos);
  // Strokes and speech onsets, each kind oldest first, then none.
  int32_t has = 0, kind = -1;
  double seconds = 0, previous[2] = {-1, -1};
  int count[2] = {0, 0};
  for (;;) {
    ASSERT_C2G2_OK(c2g2_stream_poll_event(stream, &has, &kind, &seconds));
    if (!has) break;
    ASSERT_TRUE(kind == C2G2_STREAM_EVENT_STROKE || kind == C2G2_STREAM_EVENT_SPEECH_ONSET) << kind;
    EXPECT_GT(seconds, previous[kind]);
    previous[kind] = seconds;
    ++count[kind];
  }
  EXPECT_GT(count[C2G2_STREAM_EVENT_STROKE], 0);
  EXPECT_GT(count[C2G2_STREAM_EVENT_SPEECH_ONSET], 0);
  EXPECT_EQ(c2g2_stream_poll_event(stream, nullptr, &kind, &seconds), C2G2_INVALID_ARGUMENT);
  c2g2_motion_destroy(clip);
  c2g2_stream_destroy(stream);
}

TEST_F(CApiStream, ALineStartsFromTheCharactersPose) {
  const c2g2_stream_options o = fast(0);
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  std::vector<float> poses;
  for (int b = 0; b < 2 * 42; ++b) poses.insert(poses.end(), {0.0f, 0.6f, 0.8f});
  EXPECT_EQ(c2g2_stream_start_from(stream, nullptr, 126), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_start_from(stream, poses.data(), SIZE_MAX), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("more than 4 poses"), std::string::npos)
      << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_start_from(stream, poses.data(), 100), C2G2_INVALID_ARGUMENT);
  ASSERT_C2G2_OK(c2g2_stream_start_from(stream, poses.data(), poses.size()));
  int64_t ready = 0;
  ASSERT_C2G2_OK(c2g2_stream_frames_ready(stream, &ready));
  EXPECT_EQ(ready, 2);
  const std::vector<int16_t> speech = stereo_speech(1.0);
  ASSERT_C2G2_OK(c2g2_stream_push_int16(stream, speech.data(), int64_t(speech.size() / 2), 2, 48000));
  ASSERT_C2G2_OK(c2g2_stream_end_speech(stream));
  ASSERT_C2G2_OK(c2g2_stream_process(stream, &ready));
  EXPECT_EQ(ready, 15);
  float got[126];
  size_t written = 0;
  ASSERT_C2G2_OK(c2g2_stream_read_frame(stream, 1, got, 126, &written));
  for (size_t k = 0; k < 126; ++k) EXPECT_NEAR(got[k], poses[k], 1e-6);
  EXPECT_EQ(c2g2_stream_start_from(stream, poses.data(), 126), C2G2_INVALID_ARGUMENT);
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_start_from(stream, poses.data(), 126));
  c2g2_stream_destroy(stream);
}

// Every real-length frame of a finished stream, read as a game thread would (sizes first).
std::vector<float> real_frames(const c2g2_stream* stream) {
  int64_t frames = 0;
  EXPECT_EQ(c2g2_stream_frames_ready(stream, &frames), C2G2_OK);
  std::vector<float> all;
  for (int64_t f = 0; f < frames; ++f) {
    size_t written = 0;
    EXPECT_EQ(c2g2_stream_read_frame_real(stream, f, nullptr, 0, &written), C2G2_OK);
    std::vector<float> pose(written);
    EXPECT_EQ(c2g2_stream_read_frame_real(stream, f, pose.data(), pose.size(), &written), C2G2_OK)
        << c2g2_last_error_message();
    all.insert(all.end(), pose.begin(), pose.end());
  }
  return all;
}

// A line of speech through the stream, computed on this thread.
void speak(c2g2_stream* stream, const std::vector<int16_t>& speech) {
  ASSERT_C2G2_OK(c2g2_stream_push_int16(stream, speech.data(), int64_t(speech.size() / 2), 2, 48000));
  ASSERT_C2G2_OK(c2g2_stream_end_speech(stream));
  ASSERT_C2G2_OK(c2g2_stream_process(stream, nullptr));
}

TEST_F(CApiStream, RealLengthFramesFromAReferenceInEveryForm) {
  const c2g2_stream_options o = fast(0);
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  const std::vector<float> ref = c2g2::test::speaker_reference_frame();
  const std::vector<int16_t> speech = stereo_speech(1.0);
  const auto message_has = [](const std::string& text) {
    return std::string(c2g2_last_error_message()).find(text) != std::string::npos;
  };
  float pose[126];
  size_t written = 0;
  // Bad handles, pointers, counts and values, each refused saying why; the stream goes on.
  EXPECT_EQ(c2g2_stream_set_reference(nullptr, ref.data(), ref.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("stream")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_set_reference(stream, nullptr, ref.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("bone_vectors")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_set_reference(stream, ref.data(), 3), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("126")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_set_reference(stream, ref.data(), SIZE_MAX), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("more than one frame")) << c2g2_last_error_message();
  std::vector<float> nan_ref = ref;
  nan_ref[10] = NAN;
  EXPECT_EQ(c2g2_stream_set_reference(stream, nan_ref.data(), nan_ref.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("NaN")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_set_reference_file(stream, nullptr, 0), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_set_reference_file(nullptr, "speaker.json", 0), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_set_reference_from_motion(stream, nullptr, 0), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_read_frame_real(nullptr, 0, pose, 126, &written), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_read_time_real(nullptr, 0.0, pose, 126, &written), C2G2_INVALID_ARGUMENT);
  // Without a reference there is no real-length frame to read.
  speak(stream, speech);
  EXPECT_EQ(c2g2_stream_read_frame_real(stream, 0, pose, 126, &written), C2G2_INVALID_ARGUMENT);
  EXPECT_TRUE(message_has("no reference set")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_set_reference(stream, ref.data(), ref.size()), C2G2_INVALID_ARGUMENT);  // after the first hop
  EXPECT_TRUE(message_has("reset() first")) << c2g2_last_error_message();

  // From floats: real-length frames, as many as the directions, read by frame and by time.
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_set_reference(stream, ref.data(), ref.size()));
  speak(stream, speech);
  const std::vector<float> from_floats = real_frames(stream);
  ASSERT_EQ(from_floats.size(), size_t(15 * 126));
  for (float v : from_floats) ASSERT_TRUE(std::isfinite(v));
  ASSERT_C2G2_OK(c2g2_stream_read_time_real(stream, 0.5, pose, 126, &written));
  for (size_t k = 0; k < 126; ++k)
    EXPECT_NEAR(pose[k], 0.5f * from_floats[7 * 126 + k] + 0.5f * from_floats[8 * 126 + k], 1e-6);
  EXPECT_EQ(c2g2_stream_read_frame_real(stream, 15, pose, 126, &written), C2G2_NOT_READY);
  EXPECT_TRUE(message_has("frame 15 is not ready yet")) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_stream_read_time_real(stream, -1.0, pose, 126, &written), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_stream_read_frame_real(stream, 0, pose, 10, &written), C2G2_INVALID_ARGUMENT);  // capacity

  // The same speaker from a real-length motion's frame and from its file: the same frames.
  c2g2_motion* speaker = nullptr;
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_REAL_LENGTH, 15.0, 1, ref.data(), ref.size(),
                                    &speaker));
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_set_reference_from_motion(stream, speaker, 0));
  EXPECT_EQ(c2g2_stream_set_reference_from_motion(stream, speaker, 1), C2G2_INVALID_ARGUMENT);
  speak(stream, speech);
  EXPECT_EQ(real_frames(stream), from_floats);
  const std::string dir = c2g2::test::temp_dir("capi_stream_reference"), path = dir + "/speaker.json";
  ASSERT_C2G2_OK(c2g2_motion_write_file(speaker, path.c_str(), 0));
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_set_reference_file(stream, path.c_str(), 0));
  speak(stream, speech);
  EXPECT_EQ(real_frames(stream), from_floats);
  EXPECT_EQ(c2g2_stream_set_reference_file(stream, (dir + "/missing.json").c_str(), 0), C2G2_IO);

  // count 0 removes it.
  ASSERT_C2G2_OK(c2g2_stream_reset(stream));
  ASSERT_C2G2_OK(c2g2_stream_set_reference(stream, nullptr, 0));
  speak(stream, speech);
  EXPECT_EQ(c2g2_stream_read_frame_real(stream, 0, pose, 126, &written), C2G2_INVALID_ARGUMENT);
  c2g2_motion_destroy(speaker);
  c2g2_stream_destroy(stream);
}

TEST_F(CApiStream, DestroyingAStreamWhileItsWorkerComputesReturns) {
  c2g2_stream_options o = fast(1);
  o.steps = 300;  // hops long enough to be in flight
  c2g2_stream* stream = nullptr;
  ASSERT_C2G2_OK(c2g2_stream_create(model_, &o, &stream));
  const std::vector<int16_t> speech = stereo_speech(3.0);
  ASSERT_C2G2_OK(c2g2_stream_push_int16(stream, speech.data(), int64_t(speech.size() / 2), 2, 48000));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  c2g2_stream_destroy(stream);  // a hang or a crash here fails the test
}

// Four characters on screen: four streams on one model, each with its own
// audio and game threads and its worker, line after line.
TEST_F(CApiStream, StreamSoakFourStreamsOnFourThreads) {
  const char* env = std::getenv("C2G2_STREAM_SOAK_SECONDS");
  const double seconds = env ? std::atof(env) : 60.0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int32_t pose_dim = 0;
  ASSERT_C2G2_OK(c2g2_model_pose_dim(model_, &pose_dim));
  const std::vector<int16_t> speech = stereo_speech(2.0);
  std::vector<std::thread> characters;
  std::vector<std::string> problems(4);
  std::vector<int64_t> lines(4, 0);
  for (int c = 0; c < 4; ++c)
    characters.emplace_back([&, c] {
      c2g2_stream_options o = fast(1);
      o.seed = uint64_t(c);
      c2g2_stream* stream = nullptr;
      if (c2g2_stream_create(model_, &o, &stream) != C2G2_OK) {
        problems[size_t(c)] = c2g2_last_error_message();
        return;
      }
      while (std::chrono::steady_clock::now() < until && problems[size_t(c)].empty()) {
        play(stream, speech, pose_dim, problems[size_t(c)]);
        if (c2g2_stream_reset(stream) != C2G2_OK) problems[size_t(c)] = c2g2_last_error_message();
        ++lines[size_t(c)];
      }
      c2g2_stream_destroy(stream);
    });
  for (std::thread& t : characters) t.join();
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(problems[size_t(c)], "") << "stream " << c;
    EXPECT_GT(lines[size_t(c)], 0) << "stream " << c;
  }
  std::printf("%.0f s: lines per stream %ld %ld %ld %ld\n", seconds, long(lines[0]), long(lines[1]), long(lines[2]),
              long(lines[3]));
}

}  // namespace
