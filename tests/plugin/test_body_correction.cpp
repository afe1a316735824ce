// Keeping the hands out of the body (retarget/body_capsules.h,
// retarget/body_correction.h), on the mannequin and the characters of
// ../shared/assets/characters.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>

#include "gltf/gltf_character.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "retarget/body_correction.h"
#include "retarget/retarget_presets.h"
#include "retarget/source_drivers.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

struct Outcome {
  RetargetResult plain, corrected;
  BodyCapsules body;
};

Outcome retarget_both(const GltfCharacter& ch, const BoundRetargetMap& map, const Motion& take) {
  Outcome o;
  o.body = fit_body_capsules(ch, map);
  o.plain = retarget(source_drivers(take), ch.skeleton, map);
  RetargetOptions with_body;
  with_body.body = o.body;
  o.corrected = retarget(source_drivers(take), ch.skeleton, map, with_body);
  return o;
}

// The bar: no overlap on 95% of the frames, at most 1 cm on any.
void expect_hands_out_of_the_body(const GltfCharacter& ch, const Outcome& o, const std::string& name) {
  ASSERT_TRUE(o.corrected.body_correction.has_value()) << name;
  const BodyCorrectionReport& r = *o.corrected.body_correction;
  std::vector<double> depths;
  for (int64_t f = 0; f < o.corrected.frames; ++f) depths.push_back(body_overlap_depth(ch.skeleton, o.body, o.corrected, f));
  std::sort(depths.begin(), depths.end());
  EXPECT_EQ(depths[size_t(0.95 * double(depths.size() - 1))], 0.0) << name;
  EXPECT_LE(depths.back(), 0.01) << name;
  EXPECT_DOUBLE_EQ(r.worst_depth_after, depths.back()) << name;
  EXPECT_LE(r.frames_overlapping_after, r.frames / 20) << name;
  std::printf("%s: %s\n", name.c_str(), r.text().c_str());
}

TEST(BodyCapsules, FitTheMannequinsMeshOrItsProportions) {
  for (bool with_mesh : {true, false}) {
    const GltfCharacter ch = default_character(with_mesh);
    const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
    const BodyCapsules body = fit_body_capsules(ch, map);
    EXPECT_EQ(body.from_mesh, with_mesh);
    ASSERT_EQ(body.torso.size(), 4u);  // hips → spine → chest → upperChest → neck
    ASSERT_TRUE(body.head && body.arms[0].hand && body.arms[1].forearm);
    // A 1.75 m figure: torso and head about 10 cm across their axes, hands a few centimetres.
    for (const Capsule& c : body.torso) {
      EXPECT_GT(c.radius, 0.06);
      EXPECT_LT(c.radius, 0.2);
    }
    EXPECT_GT(body.head->radius, 0.05);
    EXPECT_LT(body.head->radius, 0.15);
    EXPECT_GT(body.arms[0].hand->radius, 0.01);
    EXPECT_LT(body.arms[0].hand->radius, 0.05);
    // In the rest pose (a T-pose) nothing touches.
    RetargetResult rest;
    rest.frames = 1;
    rest.joints = ch.skeleton.joint_count();
    rest.rotations = ch.skeleton.rest_rotations();
    for (const CharacterJoint& j : ch.skeleton.joints) rest.translations.push_back(j.translation);
    EXPECT_EQ(body_overlap_depth(ch.skeleton, body, rest, 0), 0.0);
  }
}

TEST(BodyCorrection, KeepsTheHandsOutOfTheMannequinsBody) {
  const GltfCharacter ch = default_character(true);
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  const Outcome o = retarget_both(ch, map, test::generated_take());
  const BodyCorrectionReport& r = *o.corrected.body_correction;
  // The take does put the hands into the body: the correction has work to do.
  EXPECT_GT(r.worst_depth_before, 0.01);
  EXPECT_GT(r.frames_overlapping_before, r.frames / 20);
  EXPECT_GT(r.frames_corrected, 0);
  expect_hands_out_of_the_body(ch, o, "mannequin");

  // Only the upper arms turn; every other joint keeps its local rotation.
  const int upper[2] = {map[B::kLeftUpperArm], map[B::kRightUpperArm]};
  double worst_step_plain = 0.0, worst_step_corrected = 0.0, largest_turn = 0.0;
  for (int64_t f = 0; f < o.plain.frames; ++f)
    for (int j = 0; j < o.plain.joints; ++j) {
      const double turn = test::degrees_between(o.plain.rotation(f, j), o.corrected.rotation(f, j));
      if (j != upper[0] && j != upper[1]) {
        EXPECT_LT(turn, 1e-4) << ch.skeleton.joints[size_t(j)].name << " frame " << f;
        continue;
      }
      largest_turn = std::max(largest_turn, turn);
      if (f == 0) continue;
      worst_step_plain = std::max(worst_step_plain, test::degrees_between(o.plain.rotation(f - 1, j), o.plain.rotation(f, j)));
      worst_step_corrected =
          std::max(worst_step_corrected, test::degrees_between(o.corrected.rotation(f - 1, j), o.corrected.rotation(f, j)));
    }
  EXPECT_NEAR(largest_turn, r.max_deg, 0.5);
  // Eased in and out: the arms move no faster from frame to frame than a few degrees beyond the take's own.
  EXPECT_LT(worst_step_corrected, worst_step_plain + 4.0);
}

TEST(BodyCorrection, KeepsTheHandsOutOfTheThirdPartyCharacters) {
  C2G2_ASSETS_OR_SKIP(assets);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(assets + "/characters/" + c.name + "/" + c.file);
    const BoundRetargetMap map = bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name);
    const Outcome o = retarget_both(ch, map, test::generated_take());
    EXPECT_TRUE(o.body.from_mesh) << c.name;
    expect_hands_out_of_the_body(ch, o, c.name);
  }
}

TEST(BodyCorrection, AMaskWithoutTheArmsLeavesThemAlone) {
  const GltfCharacter ch = default_character(true);
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  RetargetOptions hands;
  hands.mask = "hands";
  hands.body = fit_body_capsules(ch, map);
  const RetargetResult r = retarget(source_drivers(test::generated_take()), ch.skeleton, map, hands);
  EXPECT_EQ(r.body_correction->frames_corrected, 0);
}

}  // namespace
}  // namespace c2g2
