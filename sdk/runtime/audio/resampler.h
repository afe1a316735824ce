// Streaming mono sample-rate conversion with libsamplerate: input arrives in
// blocks, output is appended as it becomes available.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "audio/speech_audio.h"

struct SRC_STATE_tag;  // libsamplerate's SRC_STATE, kept out of this header

namespace c2g2 {

class Resampler {
 public:
  // `ratio` = output rate / input rate; `label` names the input in errors.
  Resampler(double ratio, ResampleQuality quality, std::string label);
  ~Resampler();
  Resampler(const Resampler&) = delete;
  Resampler& operator=(const Resampler&) = delete;

  // Converts `frames` more samples and appends what is ready to `out`;
  // `last` marks the end of the input and flushes the filter's tail.
  void process(const float* in, int64_t frames, bool last, std::vector<float>& out);

 private:
  SRC_STATE_tag* state_;
  double ratio_;
  std::string label_;
  std::vector<float> block_;
};

}  // namespace c2g2
