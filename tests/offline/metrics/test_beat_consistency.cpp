// Beat Consistency against the complete cases of ../golden/bc (README §3, §5):
// the motion side of both normalisation variants, the per-sample score and
// the dataset average, from golden onsets and end to end from the audio.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bc_golden.h"
#include "metrics/beat_consistency.h"
#include "test_paths.h"

namespace c2g2::metrics {
namespace {

using namespace c2g2::audio;

using test::count_inexact;
using test::golden_doubles;
using test::golden_scalar;
using test::max_abs_error;
using test::open_bc_golden;
using test::relatively_close;

// A float64 sum of a few exponentials; numpy's AVX-512 power may differ from
// a correctly rounded pow by an ulp (bc0 does, the other cases match exactly).
constexpr double kScoreTolerance = 1e-12;

struct BcCase {
  const char* file;
  SkeletonKind skeleton;
  BcNormalization normalization;
};

const char* mode_name(BcNormalization n) { return n == BcNormalization::kPerFrame ? "frame" : "bone"; }

void PrintTo(const BcCase& c, std::ostream* os) { *os << c.file << "/" << mode_name(c.normalization); }

class BcGoldenCase : public ::testing::TestWithParam<BcCase> {
 protected:
  std::string tensor(const std::string& name) const { return std::string(mode_name(GetParam().normalization)) + "." + name; }

  MotionBeats beats_of(const SafetensorsFile& file) const {
    const std::vector<float> motion = file.floats("motion_dir_vec");
    const int64_t frames = file.at("motion_dir_vec").shape[0];
    return motion_beats(GetParam().skeleton, motion.data(), frames, GetParam().normalization);
  }
};

TEST_P(BcGoldenCase, ConstantsMatchTheReferenceCode) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = open_bc_golden(golden, GetParam().file);
  const MotionBeatConstants& constants = motion_beat_constants(GetParam().skeleton);
  const std::vector<int64_t> pairs = file.int64s("angle_pairs");
  ASSERT_EQ(pairs.size(), 2 * constants.pairs.size());
  for (size_t p = 0; p < constants.pairs.size(); ++p) {
    EXPECT_EQ(constants.pairs[p].first, pairs[2 * p]) << "pair " << p;
    EXPECT_EQ(constants.pairs[p].second, pairs[2 * p + 1]) << "pair " << p;
  }
  EXPECT_EQ(count_inexact(constants.change_angle, golden_doubles(file, "change_angle")), 0);
  EXPECT_EQ(constants.threshold, golden_scalar(file, "thres"));
  EXPECT_EQ(kBcSigma, golden_scalar(file, "sigma"));
}

TEST_P(BcGoldenCase, MotionBeatsMatch) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = open_bc_golden(golden, GetParam().file);
  const MotionBeats beats = beats_of(file);
  EXPECT_LE(max_abs_error(beats.angles, golden_doubles(file, tensor("angles"))), 1e-12);
  EXPECT_LE(max_abs_error(beats.angle_change, golden_doubles(file, tensor("angle_diff"))), 1e-12);
  // The official float32 run stays within the README's bound of us.
  const double f32_tolerance = GetParam().normalization == BcNormalization::kPerBone ? 5e-5 : 2e-6;
  EXPECT_LE(max_abs_error(beats.angle_change, file.floats(tensor("angle_diff_f32"))), f32_tolerance);
  EXPECT_EQ(beats.frames, file.int64s(tensor("motion_beat_frames")));
  EXPECT_EQ(count_inexact(beats.times, golden_doubles(file, tensor("motion_beat_times"))), 0);
}

TEST_P(BcGoldenCase, ScoreFromGoldenOnsetsIsExact) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = open_bc_golden(golden, GetParam().file);
  const std::vector<double> beat_times = golden_doubles(file, tensor("motion_beat_times"));
  for (const char* suffix : {"", "_v081"}) {
    SCOPED_TRACE(std::string("onsets") + suffix);
    const std::vector<double> onsets = golden_doubles(file, std::string("audio_onset_times") + suffix);
    EXPECT_TRUE(relatively_close(beat_alignment_score(onsets, beat_times), golden_scalar(file, tensor("bc_score") + suffix),
                                 kScoreTolerance));
    EXPECT_EQ(static_cast<int64_t>(onsets.size()), file.int64s(tensor("bc_weight") + suffix).at(0));
  }
}

TEST_P(BcGoldenCase, EndToEndFromAudioAndMotion) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = open_bc_golden(golden, GetParam().file);
  const std::vector<float> motion = file.floats("motion_dir_vec");
  const std::vector<float> audio = file.floats("audio");
  const int64_t frames = file.at("motion_dir_vec").shape[0];
  for (LibrosaOnsetVersion version : {LibrosaOnsetVersion::kV0_10, LibrosaOnsetVersion::kV0_8}) {
    const std::string suffix = version == LibrosaOnsetVersion::kV0_8 ? "_v081" : "";
    SCOPED_TRACE("librosa" + suffix);
    BeatConsistencyOptions options;
    options.skeleton = GetParam().skeleton;
    options.normalization = GetParam().normalization;
    options.librosa = version;
    BeatConsistency bc(options);
    ASSERT_EQ(bc.add_sample(motion.data(), frames, audio.data(), static_cast<int64_t>(audio.size())),
              BcSampleOutcome::kScored);
    EXPECT_TRUE(relatively_close(bc.value(), golden_scalar(file, tensor("bc_score") + suffix), kScoreTolerance));
    EXPECT_EQ(bc.audio_onset_count(), file.int64s(tensor("bc_weight") + suffix).at(0));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BcGoldenCase,
    ::testing::Values(BcCase{"bc0_clicks", SkeletonKind::kTedExpressive, BcNormalization::kPerFrame},
                      BcCase{"bc0_clicks", SkeletonKind::kTedExpressive, BcNormalization::kPerBone},
                      BcCase{"bc1_jfk", SkeletonKind::kTedExpressive, BcNormalization::kPerFrame},
                      BcCase{"bc1_jfk", SkeletonKind::kTedExpressive, BcNormalization::kPerBone},
                      BcCase{"bc2_noise", SkeletonKind::kTedExpressive, BcNormalization::kPerFrame},
                      BcCase{"bc2_noise", SkeletonKind::kTedExpressive, BcNormalization::kPerBone},
                      BcCase{"bc3_normcheck", SkeletonKind::kTedExpressive, BcNormalization::kPerFrame},
                      BcCase{"bc3_normcheck", SkeletonKind::kTedExpressive, BcNormalization::kPerBone},
                      BcCase{"bc4_ted", SkeletonKind::kTedGesture, BcNormalization::kPerBone}));

TEST(BcGolden, NormCheckCaseTellsTheVariantsApart) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = open_bc_golden(golden, "bc3_normcheck");
  const std::vector<float> motion = file.floats("motion_dir_vec");
  const MotionBeats frame = motion_beats(SkeletonKind::kTedExpressive, motion.data(), 34, BcNormalization::kPerFrame);
  const MotionBeats bone = motion_beats(SkeletonKind::kTedExpressive, motion.data(), 34, BcNormalization::kPerBone);
  EXPECT_EQ(frame.frames, (std::vector<int64_t>{5, 10, 16, 23, 29}));
  EXPECT_EQ(bone.frames, (std::vector<int64_t>{5, 10, 16, 20, 23, 29}));
}

TEST(BcGolden, DatasetAverageIsWeightedByOnsetCount) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile average = open_bc_golden(golden, "bc_average");
  for (BcNormalization mode : {BcNormalization::kPerFrame, BcNormalization::kPerBone}) {
    SCOPED_TRACE(mode_name(mode));
    BeatConsistencyOptions options;
    options.normalization = mode;
    BeatConsistency bc(options);
    for (const char* name : {"bc0_clicks", "bc1_jfk", "bc2_noise"}) {
      const SafetensorsFile file = open_bc_golden(golden, name);
      const std::vector<float> motion = file.floats("motion_dir_vec");
      const std::vector<float> audio = file.floats("audio");
      ASSERT_EQ(bc.add_sample(motion.data(), 34, audio.data(), static_cast<int64_t>(audio.size())),
                BcSampleOutcome::kScored);
    }
    EXPECT_EQ(bc.scored_samples(), 3);
    EXPECT_EQ(bc.audio_onset_count(), 6 + 14 + 9);
    EXPECT_TRUE(relatively_close(bc.value(), golden_scalar(average, std::string("bc_avg_main3.") + mode_name(mode)),
                                 kScoreTolerance));
  }
}

}  // namespace
}  // namespace c2g2::metrics
