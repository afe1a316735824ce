// Beat Consistency (BC, reference spec §9.5): how close the audio onsets of a
// clip lie to the motion beats — frames where the summed change of the angles
// between listed bone pairs dips to a local minimum — of its generated motion.
//
// Motion is computed in float64 from the float32 input; the official torch
// code runs in float32, which moves the angle change c_t by ≤ 5e-5 (per bone)
// or ≤ 2e-6 (per frame), below every decision margin of ../golden/bc. The
// score follows the official float64 expressions exactly.
#pragma once

#include <cstdint>
#include <vector>

#include "audio/onset_detection.h"
#include "motion/motion_beats.h"
#include "motion/skeleton.h"

namespace c2g2::metrics {

constexpr double kBcSigma = 0.1;  // seconds

// Motion beats (runtime/motion/motion_beats.h) are the SDK's gesture
// strokes too; their names stay reachable here.
using c2g2::AnglePair;
using c2g2::BcNormalization;
using c2g2::motion_beat_constants;
using c2g2::motion_beats;
using c2g2::MotionBeatConstants;
using c2g2::MotionBeats;
using c2g2::official_bc_normalization;

// Per-sample score: the mean over audio onsets a of
// e^(−min_m (a − m)² / (2σ²)). Both lists must be non-empty.
double beat_alignment_score(const std::vector<double>& audio_onset_times,
                            const std::vector<double>& motion_beat_times, double sigma = kBcSigma);

struct BeatConsistencyOptions {
  SkeletonKind skeleton = SkeletonKind::kTedExpressive;
  BcNormalization normalization = BcNormalization::kPerFrame;
  audio::LibrosaOnsetVersion librosa = audio::kBeatConsistencyLibrosa;
  double sigma = kBcSigma;
};
// What the official evaluation of `kind` computes.
BeatConsistencyOptions official_bc_options(SkeletonKind kind);

enum class BcSampleOutcome {
  kScored,
  kNoMotionBeat,  // skipped, as the official code does
  // Skipped: the official code divides by zero here (ZeroDivisionError) and
  // would abort the whole evaluation.
  kNoAudioOnset,
};

// Dataset BC: Σ S·|A| / Σ |A| over the scored samples, the official
// AverageMeter updated with n = |A|, plus a count of every skipped sample.
class BeatConsistency {
 public:
  explicit BeatConsistency(BeatConsistencyOptions options = {});

  const BeatConsistencyOptions& options() const { return options_; }

  // One sample: its motion (frames × bones × 3, as for motion_beats) and its
  // 16 kHz audio clip. The audio is analysed only when the motion has a beat.
  BcSampleOutcome add_sample(const float* unit_dir_vec, int64_t frames, const float* audio, int64_t samples);
  // The same from beat and onset times already computed.
  BcSampleOutcome add_times(const std::vector<double>& motion_beat_times,
                            const std::vector<double>& audio_onset_times);

  // NaN until a sample has been scored.
  double value() const;
  int64_t scored_samples() const { return scored_; }
  int64_t skipped_no_motion_beat() const { return skipped_no_motion_beat_; }
  int64_t skipped_no_audio_onset() const { return skipped_no_audio_onset_; }
  int64_t audio_onset_count() const { return onset_count_; }  // Σ |A|, the weight
  // Motion beats over every sample added, scored or not: BC rises with the
  // beat density alone, so a score is read beside it.
  int64_t motion_beat_count() const { return motion_beat_count_; }
  int64_t samples_added() const { return samples_added_; }

 private:
  BeatConsistencyOptions options_;
  double weighted_sum_ = 0.0;
  int64_t onset_count_ = 0;
  int64_t motion_beat_count_ = 0;
  int64_t samples_added_ = 0;
  int64_t scored_ = 0;
  int64_t skipped_no_motion_beat_ = 0;
  int64_t skipped_no_audio_onset_ = 0;
};

}  // namespace c2g2::metrics
