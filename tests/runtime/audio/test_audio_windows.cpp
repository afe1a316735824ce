// The official long-sequence windowing. Expected values were worked out by
// hand from the reference spec §8, or with CPython's float arithmetic where
// rounding makes a start differ from i * 32000.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <vector>

#include "audio/audio_windows.h"
#include "core/error.h"

namespace c2g2 {
namespace {

Waveform ramp(int64_t n) {
  Waveform w;
  w.samples.resize(static_cast<size_t>(n));
  std::iota(w.samples.begin(), w.samples.end(), 0.0f);
  return w;
}

ErrorCode error_code(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;  // did not throw
}

TEST(AudioWindows, ConstantsMatchTheOfficialCode) {
  EXPECT_EQ(kWindowSamples, 36266);        // int(34 / 15 * 16000)
  EXPECT_EQ(kTrainingClipSamples, 36267);  // round(34 / 15 * 16000)
}

TEST(AudioWindows, CountsWindowsLikeTheOfficialCode) {
  EXPECT_EQ(window_count(1), 1);
  EXPECT_EQ(window_count(16000), 1);  // 1 s
  EXPECT_EQ(window_count(36266), 1);  // just under 34/15 s
  EXPECT_EQ(window_count(36267), 2);  // a training-length clip is just over it
  EXPECT_EQ(window_count(68266), 2);  // just under 34/15 + 2 s
  EXPECT_EQ(window_count(68267), 3);
  EXPECT_EQ(window_count(160000), 5);       // 10 s: ceil(7.733 / 2) + 1
  EXPECT_EQ(window_count(176000), 6);       // 11 s
  EXPECT_EQ(window_count(960000), 30);      // 60 s: ceil(57.733 / 2) + 1
  EXPECT_EQ(window_count(57600000), 1800);  // an hour
}

TEST(AudioWindows, CountsBlendedFrames) {
  EXPECT_EQ(take_frame_count(1), 34);
  EXPECT_EQ(take_frame_count(2), 64);
  EXPECT_EQ(take_frame_count(5), 154);
  EXPECT_EQ(take_frame_count(30), 904);
  EXPECT_EQ(take_frame_count(1800), 34 + 30 * 1799);
  EXPECT_EQ(error_code([] { take_frame_count(0); }), ErrorCode::kInvalidArgument);
}

TEST(AudioWindows, StartsWhereTheOfficialFloatingPointPutsThem) {
  for (int64_t i = 0; i < 5; ++i) EXPECT_EQ(window_start_sample(160000, i), 32000 * i);
  EXPECT_EQ(window_start_sample(36267, 1), 32000);
  EXPECT_EQ(window_start_sample(36268, 1), 31999);
  EXPECT_EQ(window_start_sample(212893, 1), 31999);
  EXPECT_EQ(window_start_sample(212893, 3), 96000);
  EXPECT_EQ(window_start_sample(212893, 4), 127999);
  // 1000003 samples: 32 windows, one sample early exactly at these.
  const std::vector<int64_t> early = {1, 2, 4, 8, 15, 16, 27, 30};
  ASSERT_EQ(window_count(1000003), 32);
  for (int64_t i = 0; i < 32; ++i) {
    const bool is_early = std::find(early.begin(), early.end(), i) != early.end();
    EXPECT_EQ(window_start_sample(1000003, i), 32000 * i - (is_early ? 1 : 0)) << i;
  }
}

TEST(AudioWindows, CutsWindowsAndZeroPadsTheLast) {
  const Waveform audio = ramp(100000);  // 6.25 s: 3 windows, starting at 0, 32000, 64000
  ASSERT_EQ(window_count(audio.size()), 3);
  const std::vector<float> first = window_samples(audio, 0);
  ASSERT_EQ(first.size(), 36266u);
  EXPECT_EQ(first.front(), 0.0f);
  EXPECT_EQ(first.back(), 36265.0f);
  EXPECT_EQ(window_samples(audio, 1)[0], 32000.0f);
  const std::vector<float> last = window_samples(audio, 2);
  ASSERT_EQ(last.size(), 36266u);
  for (size_t k = 0; k < 36000; ++k) ASSERT_EQ(last[k], static_cast<float>(64000 + k)) << k;
  for (size_t k = 36000; k < last.size(); ++k) ASSERT_EQ(last[k], 0.0f) << k;

  const std::vector<float> longer = window_samples(audio, 0, kTrainingClipSamples);
  ASSERT_EQ(longer.size(), 36267u);
  EXPECT_EQ(longer.back(), 36266.0f);
  // A clip shorter than one window is all there, then zeros.
  const std::vector<float> short_clip = window_samples(ramp(10), 0);
  EXPECT_EQ(short_clip[9], 9.0f);
  EXPECT_EQ(short_clip[10], 0.0f);
}

TEST(AudioWindows, RefusesWhatTheOfficialCodeCannotWindow) {
  const Waveform audio = ramp(100000);
  EXPECT_EQ(error_code([&] { window_samples(audio, 3); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(error_code([&] { window_samples(audio, -1); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(error_code([&] { window_samples(audio, 0, 0); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(error_code([] { window_count(0); }), ErrorCode::kInvalidArgument);  // Python divides by zero
  Waveform wrong_rate = ramp(100000);
  wrong_rate.sample_rate = 22050;
  EXPECT_EQ(error_code([&] { window_samples(wrong_rate, 0); }), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace c2g2
