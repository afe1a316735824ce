#include "metrics/beat_consistency.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "audio/audio_windows.h"
#include "audio/waveform.h"
#include "core/error.h"

namespace c2g2::metrics {
namespace {

constexpr double kE = 2.718281828459045;  // math.e, raised with pow as np.power does

}  // namespace

double beat_alignment_score(const std::vector<double>& audio_onset_times,
                            const std::vector<double>& motion_beat_times, double sigma) {
  if (audio_onset_times.empty() || motion_beat_times.empty())
    fail(ErrorCode::kInvalidArgument, "beat_alignment_score: needs at least one audio onset and one motion beat");
  const double two_sigma_squared = 2 * sigma * sigma;  // evaluated left to right, as in the official code
  double sum = 0.0;
  for (double a : audio_onset_times) {
    double nearest = std::numeric_limits<double>::infinity();
    for (double m : motion_beat_times) nearest = std::min(nearest, (a - m) * (a - m));
    sum += std::pow(kE, -nearest / two_sigma_squared);
  }
  return sum / static_cast<double>(audio_onset_times.size());
}

BeatConsistencyOptions official_bc_options(SkeletonKind kind) {
  BeatConsistencyOptions options;
  options.skeleton = kind;
  options.normalization = official_bc_normalization(kind);
  return options;
}

BeatConsistency::BeatConsistency(BeatConsistencyOptions options) : options_(options) {
  if (!(options_.sigma > 0)) fail(ErrorCode::kInvalidArgument, "BeatConsistency: sigma must be positive");
}

BcSampleOutcome BeatConsistency::add_sample(const float* unit_dir_vec, int64_t frames, const float* audio,
                                            int64_t samples) {
  const MotionBeats beats = motion_beats(options_.skeleton, unit_dir_vec, frames, options_.normalization);
  // Like the official loop, a sample without a motion beat is skipped before
  // its audio is analysed.
  std::vector<double> onsets;
  if (!beats.times.empty())
    onsets = audio::onset_times(audio, samples, audio::librosa_onset_settings(options_.librosa, kSpeechSampleRate));
  return add_times(beats.times, onsets);
}

BcSampleOutcome BeatConsistency::add_times(const std::vector<double>& motion_beat_times,
                                           const std::vector<double>& audio_onset_times) {
  ++samples_added_;
  motion_beat_count_ += static_cast<int64_t>(motion_beat_times.size());
  if (motion_beat_times.empty()) {
    ++skipped_no_motion_beat_;
    return BcSampleOutcome::kNoMotionBeat;
  }
  if (audio_onset_times.empty()) {
    ++skipped_no_audio_onset_;
    return BcSampleOutcome::kNoAudioOnset;
  }
  const int64_t n = static_cast<int64_t>(audio_onset_times.size());
  weighted_sum_ += beat_alignment_score(audio_onset_times, motion_beat_times, options_.sigma) * static_cast<double>(n);
  onset_count_ += n;
  ++scored_;
  return BcSampleOutcome::kScored;
}

double BeatConsistency::value() const {
  return onset_count_ > 0 ? weighted_sum_ / static_cast<double>(onset_count_) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace c2g2::metrics
