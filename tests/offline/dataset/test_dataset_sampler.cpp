// Clip sampling (spec §2.4) and the dataset mean, on synthetic takes whose
// expected windows, audio and filter verdicts are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "dataset/clip_sampler.h"
#include "dataset/mean_dir_vec.h"
#include "motion/dir_vec.h"

namespace c2g2 {
namespace {

const SkeletonSpec& expressive() { return skeleton_spec(SkeletonKind::kTedExpressive); }

enum class Pose { kMoving, kMeanPose, kTilted, kStillHands };

// Joint positions frames × 43 × 3 in the training frame: the mean pose, with
// the hands (wrists and fingers) swung 0.2 m along x for kMoving, held 0.2 m
// out for kStillHands, and everything above the root shifted 0.2 m along x
// (a 50° spine) for kTilted.
std::vector<float> joints_of(Pose pose, int64_t frames) {
  const SkeletonSpec& s = expressive();
  const int j = s.joint_count();
  std::vector<float> out(size_t(frames * j * 3));
  for (int64_t f = 0; f < frames; ++f)
    for (int k = 0; k < j; ++k) {
      float* p = out.data() + (f * j + k) * 3;
      for (int a = 0; a < 3; ++a) p[a] = s.mean_pose[size_t(k * 3 + a)];
      const bool hand = k >= 6 && k <= 37;
      if (pose == Pose::kMoving && hand) p[0] += 0.2f * float(std::sin(double(f) * 0.7));
      if ((pose == Pose::kStillHands || pose == Pose::kTilted) && hand) p[0] += 0.2f;
      if (pose == Pose::kTilted && k > 0) p[0] += 0.2f;
    }
  return out;
}

Motion take_of(Pose pose, int64_t frames) {
  Motion m;
  m.skeleton = SkeletonKind::kTedExpressive;
  m.representation = DirRepresentation::kRealLength;
  m.fps = 15;
  m.frames = frames;
  m.dirs = joints_to_dir_vec(expressive(), joints_of(pose, frames).data(), frames);
  return m;
}

Waveform ramp(int64_t samples) {
  Waveform w;
  w.samples.resize(size_t(samples));
  for (int64_t i = 0; i < samples; ++i) w.samples[size_t(i)] = float(i);
  return w;
}

TEST(DatasetSampler, WindowCountIsTheOfficialFormula) {
  EXPECT_EQ(sampling_window_count(0), 0);
  EXPECT_EQ(sampling_window_count(41), 0);
  EXPECT_EQ(sampling_window_count(42), 1);
  EXPECT_EQ(sampling_window_count(51), 1);
  EXPECT_EQ(sampling_window_count(52), 2);
  EXPECT_EQ(sampling_window_count(953), (953 - 42) / 10 + 1);
}

TEST(DatasetSampler, AudioStartIsTheFlooredProportion) {
  EXPECT_EQ(sampling_audio_start(0, 97, 50000), 0);
  EXPECT_EQ(sampling_audio_start(10, 97, 50000), 5154);  // 5154.639... in Python
  EXPECT_EQ(sampling_audio_start(50, 100, 50000), 25000);
}

TEST(DatasetSampler, MirrorPaddingMatchesNumpySymmetric) {
  // numpy.pad(np.arange(5), (0, 17), mode='symmetric')
  const std::vector<float> numpy = {0, 1, 2, 3, 4, 4, 3, 2, 1, 0, 0, 1, 2, 3, 4, 4, 3, 2, 1, 0, 0, 1};
  EXPECT_EQ(mirror_padded_window(ramp(5), 0, 22), numpy);
  EXPECT_EQ(mirror_padded_window(ramp(5), 3, 4), std::vector<float>({3, 4, 4, 3}));
  EXPECT_THROW(mirror_padded_window(Waveform{}, 0, 3), Error);
}

TEST(DatasetSampler, ClipsAreCutSampleExact) {
  const int64_t frames = 100, samples = 50000;
  const Motion take = take_of(Pose::kMoving, frames);
  ClipSamplingStats stats;
  const std::vector<SampledClip> clips = sample_clips(take, ramp(samples), nullptr, "take", stats);
  ASSERT_EQ(clips.size(), 6u);
  EXPECT_EQ(stats.windows, 6);
  EXPECT_EQ(stats.kept, 6);
  const size_t width = size_t(expressive().dir_vec_width());
  for (size_t c = 0; c < clips.size(); ++c) {
    const int64_t start = int64_t(c) * 10;
    EXPECT_EQ(clips[c].start_frame, start);
    ASSERT_EQ(clips[c].real.size(), 34 * width);
    for (size_t i = 0; i < clips[c].real.size(); ++i)
      ASSERT_EQ(clips[c].real[i], take.dirs[size_t(start) * width + i]) << "clip " << c;
    ASSERT_EQ(clips[c].audio.size(), 36267u);
    const int64_t audio_start = start * samples / frames;  // exact here: 5000 per window
    for (int64_t i = 0; i < 36267; ++i) {
      const int64_t k = audio_start + i;
      ASSERT_EQ(clips[c].audio[size_t(i)], float(k < samples ? k : 2 * samples - 1 - k)) << "clip " << c << " " << i;
    }
  }
  // The last window runs past the end and is mirrored there.
  EXPECT_EQ(clips[5].audio[24999], 49999.0f);
  EXPECT_EQ(clips[5].audio[25000], 49999.0f);
  EXPECT_EQ(clips[5].audio[25001], 49998.0f);
}

TEST(DatasetSampler, ShortTakeGivesNoClips) {
  ClipSamplingStats stats;
  EXPECT_TRUE(sample_clips(take_of(Pose::kMoving, 41), ramp(1000), nullptr, "take", stats).empty());
  EXPECT_EQ(stats.windows, 0);
}

TEST(DatasetSampler, EachMotionFilterRejectsWhatItShould) {
  const SkeletonSpec& s = expressive();
  EXPECT_EQ(motion_filter(s, joints_of(Pose::kMoving, 42).data(), 42), ClipRejection::kNone);
  EXPECT_EQ(motion_filter(s, joints_of(Pose::kMeanPose, 42).data(), 42), ClipRejection::kPose);
  EXPECT_EQ(motion_filter(s, joints_of(Pose::kTilted, 42).data(), 42), ClipRejection::kSpineAngle);
  EXPECT_EQ(motion_filter(s, joints_of(Pose::kStillHands, 42).data(), 42), ClipRejection::kStaticMotion);

  // One wrist moving is enough to keep a window.
  std::vector<float> one_hand = joints_of(Pose::kStillHands, 42);
  for (int64_t f = 0; f < 42; ++f) one_hand[size_t((f * 43 + 7) * 3)] += 0.2f * float(std::sin(double(f)));
  EXPECT_EQ(motion_filter(s, one_hand.data(), 42), ClipRejection::kNone);
}

TEST(DatasetSampler, SpineFilterUsesMaxAndMean) {
  const SkeletonSpec& s = expressive();
  // A single 50° frame among upright ones: the max rule (> 30°) rejects.
  std::vector<float> joints = joints_of(Pose::kMoving, 42);
  const std::vector<float> tilted = joints_of(Pose::kTilted, 1);
  for (int k = 3; k < 43 * 3; ++k) joints[size_t(20 * 43 * 3 + k)] = tilted[size_t(k)];
  EXPECT_EQ(motion_filter(s, joints.data(), 42), ClipRejection::kSpineAngle);
}

TEST(DatasetSampler, TakesCountRejectionsByReason) {
  // 70 frames, windows at 0, 10, 20; the first 20 frames hold the mean pose,
  // which keeps the first window's mean distance from it below 0.02.
  Motion take = take_of(Pose::kMoving, 70);
  const std::vector<float> still = take_of(Pose::kMeanPose, 20).dirs;
  std::copy(still.begin(), still.end(), take.dirs.begin());
  ClipSamplingStats stats;
  EXPECT_EQ(select_windows(take, nullptr, "take", stats), std::vector<int64_t>({10, 20}));
  EXPECT_EQ(stats.windows, 3);
  EXPECT_EQ(stats.kept, 2);
  EXPECT_EQ(stats.rejected_pose, 1);
  ClipSamplingStats more;
  more.count(ClipRejection::kSpineAngle);
  more.count(ClipRejection::kStaticMotion);
  stats += more;
  EXPECT_EQ(stats.windows, 5);
  EXPECT_EQ(stats.rejected_spine_angle, 1);
  EXPECT_EQ(stats.rejected_motion, 1);
}

TEST(DatasetSampler, WordsFilterOnlyWithATranscript) {
  const Motion take = take_of(Pose::kMoving, 52);  // windows [0, 2.8) s and [0.667, 3.467) s
  const std::vector<TimedWord> words = {{"a", 0.1, 0.3}, {"b", 0.4, 0.6}, {"c", 3.0, 3.2}};
  ClipSamplingStats stats;
  EXPECT_EQ(select_windows(take, &words, "take", stats), std::vector<int64_t>({0}));
  EXPECT_EQ(stats.rejected_words, 1);
  const std::vector<TimedWord> touching = {{"a", 2.8, 3.0}, {"b", 3.0, 3.2}};  // start == window end
  EXPECT_EQ(select_windows(take, &touching, "take", stats), std::vector<int64_t>({10}));
  EXPECT_EQ(select_windows(take, nullptr, "take", stats).size(), 2u);
}

TEST(DatasetSampler, RejectsTakesItCannotCut) {
  ClipSamplingStats stats;
  Motion unit = take_of(Pose::kMoving, 50);
  unit.representation = DirRepresentation::kUnit;
  EXPECT_THROW(select_windows(unit, nullptr, "take", stats), Error);
  Motion fast = take_of(Pose::kMoving, 50);
  fast.fps = 30;
  EXPECT_THROW(select_windows(fast, nullptr, "take", stats), Error);
  Waveform at_48k = ramp(100);
  at_48k.sample_rate = 48000;
  EXPECT_THROW(cut_clip(take_of(Pose::kMoving, 50), at_48k, 0, "take"), Error);
  EXPECT_THROW(cut_clip(take_of(Pose::kMoving, 50), ramp(100), 17, "take"), Error);
}

TEST(DatasetMeanDirVec, IsThePlainMeanOfUnitVectors) {
  const SkeletonSpec& s = expressive();
  std::vector<float> dirs(2 * 126, 0.0f);
  for (int b = 0; b < 42; ++b) {
    dirs[size_t(b * 3)] = 2.0f;              // frame 0: +x, length 2
    dirs[size_t(126 + b * 3 + 2)] = -3.0f;   // frame 1: −z, length 3
  }
  MeanDirVecAccumulator acc(s);
  EXPECT_THROW(acc.mean(), Error);
  acc.add_real(dirs.data(), 2);
  const std::vector<float> mean = acc.mean();
  for (int b = 0; b < 42; ++b) {
    EXPECT_FLOAT_EQ(mean[size_t(b * 3)], 0.5f);
    EXPECT_FLOAT_EQ(mean[size_t(b * 3 + 1)], 0.0f);
    EXPECT_FLOAT_EQ(mean[size_t(b * 3 + 2)], -0.5f);
  }
  EXPECT_EQ(find_mean_dir_vec_source("computed"), MeanDirVecSource::kComputed);
  EXPECT_FALSE(find_mean_dir_vec_source("mean"));
}

}  // namespace
}  // namespace c2g2
