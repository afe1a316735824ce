// Mono audio as the models consume it: float samples on libsndfile's [-1, 1]
// scale, at the rate the official code uses throughout (16 kHz).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace c2g2 {

constexpr int kSpeechSampleRate = 16000;

struct Waveform {
  std::vector<float> samples;
  int sample_rate = kSpeechSampleRate;

  int64_t size() const { return static_cast<int64_t>(samples.size()); }
  double duration_seconds() const { return sample_rate > 0 ? static_cast<double>(samples.size()) / sample_rate : 0.0; }
};

// Throws kInvalidArgument "<label>: sample N (at T s) is NaN" when a sample is
// not finite or beyond ±kMaxSpeechSample (core/limits.h): the loaders never
// give such samples, a caller's own buffer might.
void check_samples(const float* samples, int64_t count, int sample_rate, const std::string& label);

}  // namespace c2g2
