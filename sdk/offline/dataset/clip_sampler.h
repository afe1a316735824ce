// Training clips from one take, exactly as the official cache builder cuts
// them (reference spec §2.4): 42-frame windows every 10 frames of 15 fps
// motion, the audio under each window with mirror padding past the end, the
// ≥2-words filter when a transcript exists, then the three motion filters on
// the window's joint positions. Kept windows are cropped to their first 34
// frames and 36 267 samples, the length a dataset item has (§2.5).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "audio/audio_windows.h"
#include "audio/timed_word.h"
#include "audio/waveform.h"
#include "motion/motion.h"

namespace c2g2 {

constexpr int kSamplingWindowFrames = 42;   // round(34 × 1.25) in Python (banker's rounding)
constexpr int kSamplingStrideFrames = 10;   // subdivision_stride
constexpr int64_t kSamplingWindowSamples =  // int(42/15 · 16000)
    static_cast<int64_t>(double(kSamplingWindowFrames) / kMotionFps * kSpeechSampleRate);
static_assert(kSamplingWindowSamples == 44800, "42/15 s at 16 kHz");

// Why a window was dropped; the motion reasons in the official test order.
enum class ClipRejection { kNone, kWords, kPose, kSpineAngle, kStaticMotion };
const char* rejection_name(ClipRejection reason);  // "words" | "pose" | "spine_angle" | "motion"

struct ClipSamplingStats {
  int64_t windows = 0;
  int64_t kept = 0;
  int64_t rejected_words = 0;
  int64_t rejected_pose = 0;
  int64_t rejected_spine_angle = 0;
  int64_t rejected_motion = 0;

  void count(ClipRejection reason);
  ClipSamplingStats& operator+=(const ClipSamplingStats& other);
};

struct SampledClip {
  int64_t start_frame = 0;  // in the take, 15 fps
  std::vector<float> real;   // kWindowFrames × bones × 3, child − parent
  std::vector<float> audio;  // kTrainingClipSamples, 16 kHz
};

// floor((frames − 42)/10) + 1, or 0 for a take shorter than one window.
int64_t sampling_window_count(int64_t frames);
// floor(start_frame / frames · samples), as the official float expression.
int64_t sampling_audio_start(int64_t start_frame, int64_t frames, int64_t samples);
// `length` samples from `start`; past the end the signal continues as
// numpy.pad(mode='symmetric') extends it: mirrored with the edge repeated.
std::vector<float> mirror_padded_window(const Waveform& audio, int64_t start, int64_t length);

// The motion filter on joint positions (frames × joints × 3, at least one
// frame) in the training data's frame: first failing test, or kNone.
ClipRejection motion_filter(const SkeletonSpec& spec, const float* joints, int64_t frames);

// The start frames of the windows of `take` that pass the filters, each
// window counted in `stats`. `take` must be real length at 15 fps. Motions
// carry no root translation, so for the pose test the joints are placed with
// the root at mean_pose's root, where the training data has it. `words`
// null: no transcript, the words filter is skipped.
std::vector<int64_t> select_windows(const Motion& take, const std::vector<TimedWord>* words,
                                    const std::string& label, ClipSamplingStats& stats);
// The clip of the window at `start_frame`; `audio` is the take's, 16 kHz.
SampledClip cut_clip(const Motion& take, const Waveform& audio, int64_t start_frame, const std::string& label);
// Both of the above, for a whole take.
std::vector<SampledClip> sample_clips(const Motion& take, const Waveform& audio, const std::vector<TimedWord>* words,
                                      const std::string& label, ClipSamplingStats& stats);

}  // namespace c2g2
