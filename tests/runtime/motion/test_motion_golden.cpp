// The skeleton tables and the joint reconstruction against tensors produced
// by the official code (../shared/golden/sampler_500.safetensors).
#include <gtest/gtest.h>

#include "io/safetensors.h"
#include "motion/dir_vec.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

const SkeletonSpec& expressive() { return skeleton_spec(SkeletonKind::kTedExpressive); }

TEST(MotionGolden, TablesEqualTheOfficialConstants) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const auto file = SafetensorsFile::open(golden + "/sampler_500.safetensors");
  file.expect("const.mean_dir_vec", DType::kF32, {126});
  file.expect("const.bone_length", DType::kF32, {42});
  const std::vector<float> mean = file.floats("const.mean_dir_vec");
  for (size_t i = 0; i < mean.size(); ++i)
    EXPECT_EQ(expressive().mean_dir_vec[i], mean[i]) << "mean_dir_vec[" << i << "]";
  const std::vector<float> lengths = file.floats("const.bone_length");
  for (size_t b = 0; b < lengths.size(); ++b)
    EXPECT_EQ(static_cast<float>(expressive().bones[b].length), lengths[b]) << "bone " << b;
}

TEST(MotionGolden, JointsMatchConvertDirVecToPose) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const auto file = SafetensorsFile::open(golden + "/sampler_500.safetensors");
  file.expect("output.dir_vec_plus_mean", DType::kF32, {1, 34, 126});
  file.expect("output.joints", DType::kF32, {1, 34, 43, 3});
  const std::vector<float> dirs = file.floats("output.dir_vec_plus_mean");
  const std::vector<float> expected = file.floats("output.joints");
  const std::vector<float> joints = dir_vec_to_joints(expressive(), dirs.data(), 34);
  ASSERT_EQ(joints.size(), expected.size());
  size_t bit_exact = 0;
  for (size_t i = 0; i < joints.size(); ++i) {
    EXPECT_NEAR(joints[i], expected[i], 1e-6) << "frame " << i / 129 << " joint " << i % 129 / 3 << " axis " << i % 3;
    bit_exact += joints[i] == expected[i];
  }
  // float64 sums with the decimal lengths reproduce the official numpy result
  // exactly; only a build that fuses multiply-adds (e.g. -ffp-contract=fast
  // with FMA) may move a last bit, and then only this count fails.
  EXPECT_EQ(bit_exact, joints.size());
}

TEST(MotionGolden, MeanIsAddedLikeTheOfficialCode) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const auto file = SafetensorsFile::open(golden + "/sampler_500.safetensors");
  std::vector<float> dirs = file.floats("output.dir_vec");
  const std::vector<float> expected = file.floats("output.dir_vec_plus_mean");
  add_mean_dir_vec(expressive(), dirs.data(), 34);
  for (size_t i = 0; i < dirs.size(); ++i) EXPECT_NEAR(dirs[i], expected[i], 1e-7) << i;
}

}  // namespace
}  // namespace c2g2
