// The guard on the speaker decoder's bone lengths: lengths inside the bound
// pass untouched, lengths outside land on it with their direction kept, and
// bones it cannot measure are left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "model/bone_length_bound.h"

namespace c2g2::model {
namespace {

torch::Tensor lengths(const torch::Tensor& v) { return v.view({v.size(0), v.size(1), -1, 3}).norm(2, -1); }

TEST(BoneLengthBound, LeavesLengthsInsideTheBoundUntouched) {
  torch::manual_seed(3);
  const torch::Tensor reference = torch::randn({2, 12});
  // Every bone 0.9–1.1 times its reference length, in a random direction.
  torch::Tensor dirs = torch::randn({2, 5, 4, 3});
  dirs = dirs / dirs.norm(2, -1, true);
  const torch::Tensor scale = 0.9 + 0.2 * torch::rand({2, 5, 4, 1});
  const torch::Tensor ref_len = reference.view({2, 1, 4, 3}).norm(2, -1, true);
  const torch::Tensor real = (dirs * ref_len * scale).view({2, 5, 12});
  EXPECT_TRUE(torch::allclose(bound_bone_lengths(real, reference, 1.25), real, 0, 1e-6));
}

TEST(BoneLengthBound, MovesOutliersOntoTheBoundKeepingTheirDirection) {
  // One reference per batch item: bone lengths 1 and 2 in the first, 0.5 and 4 in the second.
  const torch::Tensor reference = torch::tensor({1.f, 0.f, 0.f, 0.f, 2.f, 0.f, 0.5f, 0.f, 0.f, 0.f, 0.f, 4.f}).view({2, 6});
  torch::Tensor real = torch::zeros({2, 1, 6});
  real[0][0] = torch::tensor({0.f, 30.f, 40.f, 0.f, 0.1f, 0.f});    // 50× too long, 20× too short
  real[1][0] = torch::tensor({0.f, 0.f, -0.55f, 3.f, 0.f, 4.f});   // 1.1× (inside), 1.25× too long
  const torch::Tensor out = bound_bone_lengths(real, reference, 1.2);
  const torch::Tensor len = lengths(out);
  EXPECT_NEAR(len[0][0][0].item<float>(), 1.2f, 1e-5);
  EXPECT_NEAR(len[0][0][1].item<float>(), 2.f / 1.2f, 1e-5);
  EXPECT_NEAR(len[1][0][0].item<float>(), 0.55f, 1e-6) << "inside the bound";
  EXPECT_NEAR(len[1][0][1].item<float>(), 4.8f, 1e-5);
  const torch::Tensor bones_in = real.view({2, 1, 2, 3}), bones_out = out.view({2, 1, 2, 3});
  const torch::Tensor cosine = (bones_in * bones_out).sum(-1) / (bones_in.norm(2, -1) * bones_out.norm(2, -1));
  EXPECT_TRUE(torch::allclose(cosine, torch::ones_like(cosine), 0, 1e-6)) << "a direction changed";
}

TEST(BoneLengthBound, LeavesUnmeasurableBonesAlone) {
  // Bone 0 has no reference length; bone 1's output vector is zero.
  const torch::Tensor reference = torch::tensor({0.f, 0.f, 0.f, 1.f, 0.f, 0.f}).view({1, 6});
  const torch::Tensor real = torch::tensor({5.f, 0.f, 0.f, 0.f, 0.f, 0.f}).view({1, 1, 6});
  const torch::Tensor out = bound_bone_lengths(real, reference, 1.1);
  EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
  EXPECT_TRUE(torch::equal(out, real));
}

TEST(BoneLengthBound, TellsALengthOnTheBound) {
  EXPECT_TRUE(on_bone_length_bound(1.25, 1.25));
  EXPECT_TRUE(on_bone_length_bound(1.0 / 1.25, 1.25));
  EXPECT_TRUE(on_bone_length_bound(1.2500001, 1.25)) << "float rounding of a bounded length";
  EXPECT_FALSE(on_bone_length_bound(1.24, 1.25));
  EXPECT_FALSE(on_bone_length_bound(0.81, 1.25));
  EXPECT_FALSE(on_bone_length_bound(1.0, 1.25));
}

}  // namespace
}  // namespace c2g2::model
