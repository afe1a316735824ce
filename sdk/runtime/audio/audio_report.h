// What loading did to a speech input and what it found in it. Silent and
// clipped audio are accepted on purpose (the model then produces rest-like
// motion); the report lets callers warn about them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace c2g2 {

// A sample counts as clipped at or beyond this fraction of its format's
// largest positive value.
constexpr double kClipLevel = 0.999;
// Audio whose 16 kHz mono RMS is below -80 dBFS counts as silent.
constexpr double kSilenceRms = 1e-4;
// audio_warnings() mentions clipping once at least this fraction is clipped.
constexpr double kClipWarningFraction = 1e-3;

struct AudioReport {
  std::string source;  // path or caller's label
  std::string format;  // e.g. "WAV (Microsoft), Signed 16 bit PCM"
  int original_sample_rate = 0;
  int original_channels = 0;
  int64_t original_frames = 0;
  double original_duration_seconds = 0;
  // Over the decoded input samples of every channel, before mixing.
  double clipped_fraction = 0;
  // Decoded samples beyond [-1, 1] (a float file may hold any finite value),
  // clipped to it, and the largest magnitude among them.
  int64_t out_of_range_samples = 0;
  double out_of_range_peak = 0;
  // Over the 16 kHz mono result.
  float peak = 0;
  double rms = 0;
  bool is_silent = false;
};

// One line per noteworthy finding (silence, clipping, samples beyond full
// scale), each naming the source.
std::vector<std::string> audio_warnings(const AudioReport& report);

}  // namespace c2g2
