#include "dataset/clip_sampler.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace c2g2 {
namespace {

// MotionPreprocessor thresholds (spec §2.4 step 5).
constexpr double kPoseDiffThreshold = 0.02;
constexpr double kSpineMaxDegrees = 30.0;
constexpr double kSpineMeanDegrees = 20.0;
constexpr double kWristVarianceThreshold = 0.0014;

const float* joint_at(const float* joints, int joint_count, int64_t frame, int joint) {
  return joints + (frame * joint_count + joint) * 3;
}

bool is_near_mean_pose(const SkeletonSpec& spec, const float* joints, int64_t frames) {
  const int j = spec.joint_count();
  double sum = 0.0;
  for (int64_t f = 0; f < frames; ++f)
    for (int k = 0; k < 3 * j; ++k) sum += std::abs(double(joints[f * 3 * j + k]) - spec.mean_pose[size_t(k)]);
  return sum / double(frames * 3 * j) < kPoseDiffThreshold;
}

// Angle of joint0 → joint1 against straight up (−y, y points down).
bool is_spine_tilted(const SkeletonSpec& spec, const float* joints, int64_t frames) {
  double max_deg = 0.0, sum_deg = 0.0;
  for (int64_t f = 0; f < frames; ++f) {
    const float* a = joint_at(joints, spec.joint_count(), f, 0);
    const float* b = joint_at(joints, spec.joint_count(), f, 1);
    const double v[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    // A zero spine gives NaN in numpy, which fails both comparisons.
    if (!(norm > 0.0)) continue;
    const double deg = std::acos(std::clamp(-v[1] / norm, -1.0, 1.0)) * 180.0 / M_PI;
    max_deg = std::max(max_deg, deg);
    sum_deg += deg;
  }
  return max_deg > kSpineMaxDegrees || sum_deg / double(frames) > kSpineMeanDegrees;
}

// Σ over x, y, z of the population variance of one joint's track.
double track_variance(const SkeletonSpec& spec, const float* joints, int64_t frames, int joint) {
  double total = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    double mean = 0.0;
    for (int64_t f = 0; f < frames; ++f) mean += joint_at(joints, spec.joint_count(), f, joint)[axis];
    mean /= double(frames);
    double var = 0.0;
    for (int64_t f = 0; f < frames; ++f) {
      const double d = joint_at(joints, spec.joint_count(), f, joint)[axis] - mean;
      var += d * d;
    }
    total += var / double(frames);
  }
  return total;
}

bool is_static(const SkeletonSpec& spec, const float* joints, int64_t frames) {
  return track_variance(spec, joints, frames, spec.joint_index("left_wrist")) < kWristVarianceThreshold &&
         track_variance(spec, joints, frames, spec.joint_index("right_wrist")) < kWristVarianceThreshold;
}

int64_t words_in_range(const std::vector<TimedWord>& words, double start_s, double end_s) {
  return std::count_if(words.begin(), words.end(),
                       [&](const TimedWord& w) { return w.start_s < end_s && w.end_s > start_s; });
}

}  // namespace

const char* rejection_name(ClipRejection reason) {
  switch (reason) {
    case ClipRejection::kNone: return "none";
    case ClipRejection::kWords: return "words";
    case ClipRejection::kPose: return "pose";
    case ClipRejection::kSpineAngle: return "spine_angle";
    case ClipRejection::kStaticMotion: return "motion";
  }
  return "unknown";
}

void ClipSamplingStats::count(ClipRejection reason) {
  ++windows;
  switch (reason) {
    case ClipRejection::kNone: ++kept; break;
    case ClipRejection::kWords: ++rejected_words; break;
    case ClipRejection::kPose: ++rejected_pose; break;
    case ClipRejection::kSpineAngle: ++rejected_spine_angle; break;
    case ClipRejection::kStaticMotion: ++rejected_motion; break;
  }
}

ClipSamplingStats& ClipSamplingStats::operator+=(const ClipSamplingStats& o) {
  windows += o.windows;
  kept += o.kept;
  rejected_words += o.rejected_words;
  rejected_pose += o.rejected_pose;
  rejected_spine_angle += o.rejected_spine_angle;
  rejected_motion += o.rejected_motion;
  return *this;
}

int64_t sampling_window_count(int64_t frames) {
  return frames < kSamplingWindowFrames ? 0 : (frames - kSamplingWindowFrames) / kSamplingStrideFrames + 1;
}

int64_t sampling_audio_start(int64_t start_frame, int64_t frames, int64_t samples) {
  return static_cast<int64_t>(std::floor(double(start_frame) / double(frames) * double(samples)));
}

std::vector<float> mirror_padded_window(const Waveform& audio, int64_t start, int64_t length) {
  const int64_t n = audio.size();
  if (n == 0 || start < 0 || length < 0)
    fail(ErrorCode::kInvalidArgument, "mirror_padded_window: start " + std::to_string(start) + ", length " +
                                          std::to_string(length) + " of a " + std::to_string(n) + "-sample signal");
  std::vector<float> out(static_cast<size_t>(length));
  for (int64_t i = 0; i < length; ++i) {
    const int64_t m = (start + i) % (2 * n);  // the symmetric extension has period 2n
    out[size_t(i)] = audio.samples[size_t(m < n ? m : 2 * n - 1 - m)];
  }
  return out;
}

ClipRejection motion_filter(const SkeletonSpec& spec, const float* joints, int64_t frames) {
  if (frames < 1) fail(ErrorCode::kInvalidArgument, "motion_filter: no frames");
  if (is_near_mean_pose(spec, joints, frames)) return ClipRejection::kPose;
  if (is_spine_tilted(spec, joints, frames)) return ClipRejection::kSpineAngle;
  if (is_static(spec, joints, frames)) return ClipRejection::kStaticMotion;
  return ClipRejection::kNone;
}

std::vector<int64_t> select_windows(const Motion& take, const std::vector<TimedWord>* words,
                                    const std::string& label, ClipSamplingStats& stats) {
  take.validate(label);
  if (take.representation != DirRepresentation::kRealLength)
    fail(ErrorCode::kInvalidArgument, label + ": clips are cut from real-length motion, this one is " +
                                          representation_name(take.representation));
  if (take.fps != kMotionFps)
    fail(ErrorCode::kInvalidArgument,
         label + ": motion is at " + std::to_string(take.fps) + " fps, clips are cut at 15 fps");
  const SkeletonSpec& spec = take.spec();
  const size_t joint_floats = size_t(spec.joint_count()) * 3;
  std::vector<float> joints = take.joint_positions();
  // Root at mean_pose's root: the frame the pose threshold was tuned in.
  for (size_t i = 0; i < joints.size(); ++i) joints[i] += spec.mean_pose[i % 3];

  std::vector<int64_t> kept;
  const int64_t windows = sampling_window_count(take.frames);
  for (int64_t w = 0; w < windows; ++w) {
    const int64_t start = w * kSamplingStrideFrames;
    const int64_t end = start + kSamplingWindowFrames;
    if (words && words_in_range(*words, double(start) / kMotionFps, double(end) / kMotionFps) < 2) {
      stats.count(ClipRejection::kWords);
      continue;
    }
    const ClipRejection verdict =
        motion_filter(spec, joints.data() + size_t(start) * joint_floats, kSamplingWindowFrames);
    stats.count(verdict);
    if (verdict == ClipRejection::kNone) kept.push_back(start);
  }
  return kept;
}

SampledClip cut_clip(const Motion& take, const Waveform& audio, int64_t start_frame, const std::string& label) {
  if (audio.sample_rate != kSpeechSampleRate || audio.size() == 0)
    fail(ErrorCode::kInvalidArgument, label + ": audio must be non-empty 16 kHz, got " +
                                          std::to_string(audio.size()) + " samples at " +
                                          std::to_string(audio.sample_rate) + " Hz");
  if (start_frame < 0 || start_frame + kWindowFrames > take.frames)
    fail(ErrorCode::kInvalidArgument, label + ": no clip starts at frame " + std::to_string(start_frame) +
                                          " of a " + std::to_string(take.frames) + "-frame take");
  const size_t frame_floats = size_t(take.spec().dir_vec_width());
  SampledClip clip;
  clip.start_frame = start_frame;
  const auto first = take.dirs.begin() + static_cast<std::ptrdiff_t>(size_t(start_frame) * frame_floats);
  clip.real.assign(first, first + static_cast<std::ptrdiff_t>(size_t(kWindowFrames) * frame_floats));
  // The 44 800-sample window truncated to 36 267 is its first 36 267.
  clip.audio = mirror_padded_window(audio, sampling_audio_start(start_frame, take.frames, audio.size()),
                                    kTrainingClipSamples);
  return clip;
}

std::vector<SampledClip> sample_clips(const Motion& take, const Waveform& audio, const std::vector<TimedWord>* words,
                                      const std::string& label, ClipSamplingStats& stats) {
  std::vector<SampledClip> clips;
  for (int64_t start : select_windows(take, words, label, stats)) clips.push_back(cut_clip(take, audio, start, label));
  return clips;
}

}  // namespace c2g2
