// Turns interleaved float audio of any rate and channel count, fed in blocks,
// into the 16 kHz mono waveform: checks every sample (NaN and Inf refused,
// values beyond [-1, 1] clipped to it), averages the channels,
// resamples, and gathers the AudioReport on the way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "audio/resampler.h"
#include "audio/speech_audio.h"

namespace c2g2 {

// ceil(frames * 16000 / sample_rate), the length librosa.resample gives too.
int64_t speech_length(int64_t frames, int sample_rate);

// What mixing found: samples at or beyond the clip level, beyond full scale.
struct MixCounts {
  int64_t clipped = 0;
  int64_t out_of_range = 0;
  double out_of_range_peak = 0;
};

// Averages `frames` interleaved frames of `channels` into `mono`, clipping
// samples beyond [-1, 1] to it. A NaN or infinite sample is refused
// (kInvalidArgument naming `label`, its frame, counted from `first_frame`,
// and channel). `clip_threshold`: the level counted as clipped.
void mix_to_mono(const float* interleaved, int64_t frames, int channels, int sample_rate, int64_t first_frame,
                 const std::string& label, double clip_threshold, float* mono, MixCounts& counts);

class SpeechConverter {
 public:
  // `sample_rate` and `channels` must already be validated. `full_scale` is
  // the encoding's largest positive value (see SoundFile::full_scale);
  // `declared_frames` (-1: unknown) is checked against the duration limit
  // before any decoding and sizes the output.
  SpeechConverter(std::string label, int sample_rate, int channels, double full_scale, int64_t declared_frames,
                  const AudioLoadOptions& options);

  void push(const float* interleaved, int64_t frames);
  // kInvalidArgument when no frame was pushed.
  SpeechAudio finish(const std::string& format);

 private:
  // `at_least`: the input may go on beyond `frames`.
  void check_duration(int64_t frames, bool at_least) const;
  void push_block(const float* interleaved, int64_t frames);

  std::string label_;
  int sample_rate_;
  int channels_;
  double clip_threshold_;
  int64_t max_frames_;
  std::optional<Resampler> resampler_;  // empty when the input is already 16 kHz
  std::vector<float> mono_;
  std::vector<float> samples_;
  int64_t frames_ = 0;
  MixCounts counts_;
};

}  // namespace c2g2
