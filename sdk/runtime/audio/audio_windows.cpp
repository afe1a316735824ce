#include "audio/audio_windows.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace c2g2 {
namespace {

// The official constants, computed as the Python code computes them.
constexpr double kUnitTime = double(kWindowFrames) / kMotionFps;                  // 2.2666... s
constexpr double kStrideTime = double(kWindowFrames - kSeedFrames) / kMotionFps;  // 2.0 s

double clip_length(int64_t num_samples) {
  if (num_samples <= 0)
    fail(ErrorCode::kInvalidArgument,
         "audio windows: the clip has " + std::to_string(num_samples) + " samples, at least one is needed");
  return static_cast<double>(num_samples) / kSpeechSampleRate;
}

}  // namespace

int64_t window_count(int64_t num_samples) {
  const double length = clip_length(num_samples);
  if (length < kUnitTime) return 1;
  return static_cast<int64_t>(std::ceil((length - kUnitTime) / kStrideTime)) + 1;
}

int64_t window_start_sample(int64_t num_samples, int64_t window) {
  const double length = clip_length(num_samples);
  const int64_t count = window_count(num_samples);
  if (window < 0 || window >= count)
    fail(ErrorCode::kInvalidArgument, "audio windows: window " + std::to_string(window) + " does not exist (the " +
                                          std::to_string(num_samples) + "-sample clip has " + std::to_string(count) +
                                          ")");
  const double start_time = static_cast<double>(window) * kStrideTime;
  return static_cast<int64_t>(std::floor(start_time / length * static_cast<double>(num_samples)));
}

int64_t take_frame_count(int64_t windows) {
  if (windows < 1)
    fail(ErrorCode::kInvalidArgument, "audio windows: " + std::to_string(windows) + " windows, at least one is needed");
  return kWindowFrames + (kWindowFrames - kSeedFrames) * (windows - 1);
}

std::vector<float> window_samples(const Waveform& audio, int64_t window, int64_t window_len) {
  if (audio.sample_rate != kSpeechSampleRate)
    fail(ErrorCode::kInvalidArgument, "audio windows: the waveform is at " + std::to_string(audio.sample_rate) +
                                          " Hz, windows are cut from 16000 Hz audio");
  if (window_len <= 0)
    fail(ErrorCode::kInvalidArgument,
         "audio windows: window length " + std::to_string(window_len) + " is not positive");
  const int64_t start = window_start_sample(audio.size(), window);
  const int64_t end = std::min(audio.size(), start + window_len);
  std::vector<float> out(static_cast<size_t>(window_len), 0.0f);
  std::copy(audio.samples.begin() + start, audio.samples.begin() + end, out.begin());
  return out;
}

}  // namespace c2g2
