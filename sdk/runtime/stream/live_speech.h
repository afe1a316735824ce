// Speech as a live source delivers it: interleaved float or int16 chunks of
// any size, rate and channel count, turned into 16 kHz mono as they arrive
// (the same mixing and checks as the file loaders, libsamplerate's streaming
// conversion). The first chunk fixes the rate and channels until clear().
// Not thread-safe: the stream guards it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "audio/resampler.h"
#include "audio/speech_converter.h"

namespace c2g2 {

class LiveSpeech {
 public:
  explicit LiveSpeech(std::string label) : label_(std::move(label)) {}

  // kInvalidArgument for a rate or channel count outside the loaders' limits,
  // or other than the first chunk's, a NaN or infinite sample, or a push
  // after finish(). Samples beyond [-1, 1] are clipped to it.
  void push(const float* interleaved, int64_t frames, int sample_rate, int channels);
  void push(const int16_t* interleaved, int64_t frames, int sample_rate, int channels);
  // The end of the speech: the resampler's tail is flushed.
  void finish();
  bool finished() const { return finished_; }

  // 16 kHz samples converted so far, counted from the start; samples before
  // first_kept() have been dropped (drop_before).
  int64_t size() const { return first_kept_ + static_cast<int64_t>(samples_.size()); }
  int64_t first_kept() const { return first_kept_; }
  // Copies samples [begin, begin + count) into `dst`, zero where there are none
  // (before the start, after the end, or dropped).
  void copy(int64_t begin, int64_t count, float* dst) const;
  // Frees the samples before `sample` (they are no longer needed).
  void drop_before(int64_t sample);
  // Input samples (at the source rate) beyond full scale, since the start.
  int64_t out_of_range_samples() const { return counts_.out_of_range; }

  // Forgets everything: the next push may have another rate and channel count.
  void clear();

 private:
  void check_format(int sample_rate, int channels, int64_t frames);
  void push_mono(const float* mono, int64_t frames);

  std::string label_;
  std::optional<int> sample_rate_;
  int channels_ = 0;
  std::optional<Resampler> resampler_;
  std::vector<float> mono_;
  std::vector<float> samples_;
  int64_t first_kept_ = 0;
  int64_t input_frames_ = 0;
  MixCounts counts_;
  bool finished_ = false;
};

}  // namespace c2g2
