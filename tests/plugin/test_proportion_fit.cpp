// Fitting the hands to a stylised character's proportions
// (retarget/proportion_fit.h): on the mannequin with short arms and a large
// head, measured here with the test's own forward kinematics against the
// generated skeleton's joint positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>

#include "core/limits.h"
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

constexpr double kArmScale = 0.7, kHeadScale = 1.6;

// The mannequin's skeleton (capsules from its proportions) with upper arms,
// forearms, hands and fingers 0.7 as long and the head 1.6 as tall: the
// usual game character's short arms and large head.
GltfCharacter stylised_mannequin() {
  GltfCharacter ch = default_character(false);
  std::vector<char> in_arm(ch.skeleton.joints.size(), 0);
  for (size_t j = 0; j < ch.skeleton.joints.size(); ++j) {
    CharacterJoint& joint = ch.skeleton.joints[j];
    const int p = joint.parent;
    const bool below_upper_arm =
        p >= 0 && (in_arm[size_t(p)] || ch.skeleton.joints[size_t(p)].name == "leftUpperArm" ||
                   ch.skeleton.joints[size_t(p)].name == "rightUpperArm");
    in_arm[j] = below_upper_arm;
    if (below_upper_arm) joint.translation *= kArmScale;
    if (joint.name == "headEnd") joint.translation *= kHeadScale;
  }
  return ch;
}

BoundRetargetMap detected(const GltfCharacter& ch) {
  return bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "stylised mannequin");
}

RetargetResult retarget_with(const GltfCharacter& ch, const BoundRetargetMap& map, ProportionMode mode,
                             bool body = false, const Motion& take = test::generated_take()) {
  RetargetOptions o;
  o.proportions = mode;
  if (body) o.body = fit_body_capsules(ch, map);
  return retarget(source_drivers(take), ch.skeleton, map, o);
}

// Per frame and side, a wrist from its own shoulder in shoulder widths
// (canonical axes: x left, y up, z forward).
using Wrists = std::vector<std::array<glm::dvec3, 2>>;

Wrists generated_wrists(const Motion& take) {
  const std::vector<float> joints = take.joint_positions();
  Wrists out(size_t(take.frames));
  for (int64_t f = 0; f < take.frames; ++f) {
    auto at = [&](const std::string& n) { return test::ted_joint(take, joints, f, n); };
    const double width = glm::length(at("left_shoulder") - at("right_shoulder"));
    for (int s = 0; s < 2; ++s) {
      const std::string side = s == 0 ? "left_" : "right_";
      out[size_t(f)][size_t(s)] = (at(side + "wrist") - at(side + "shoulder")) / width;
    }
  }
  return out;
}

// The character has no base clip, so its frame is the rest one.
Wrists character_wrists(const CharacterSkeleton& sk, const BoundRetargetMap& map, const RetargetResult& r) {
  std::vector<glm::dquat> rest_rot;
  std::vector<glm::dvec3> rest;
  sk.rest_pose(rest_rot, rest);
  const int shoulder[2] = {map[B::kLeftUpperArm], map[B::kRightUpperArm]};
  const int wrist[2] = {map[B::kLeftHand], map[B::kRightHand]};
  const double width = glm::length(rest[size_t(shoulder[0])] - rest[size_t(shoulder[1])]);
  const glm::dmat3 to_canonical = glm::transpose(map.character_frame);
  Wrists out(size_t(r.frames));
  for (int64_t f = 0; f < r.frames; ++f) {
    const std::vector<glm::dvec3> p = test::world_positions(sk, r, f);
    for (int s = 0; s < 2; ++s)
      out[size_t(f)][size_t(s)] = to_canonical * (p[size_t(wrist[s])] - p[size_t(shoulder[s])]) / width;
  }
  return out;
}

struct IntentError {
  double height = 0.0, forward = 0.0;  // mean |difference| over the compared frames, shoulder widths
  int64_t compared = 0;                 // hands compared (frames × sides)
};

// How far the character's wrists are from the gesture's height and forward
// distance, on the hands whose height and forward distance the character's
// arm can reach (`reach` in shoulder widths).
IntentError intent_error(const Wrists& generated, const Wrists& character, double reach) {
  IntentError e;
  for (size_t f = 0; f < generated.size(); ++f)
    for (size_t s = 0; s < 2; ++s) {
      const glm::dvec3 g = generated[f][s], c = character[f][s];
      if (glm::length(glm::dvec2(g.y, g.z)) > 0.95 * reach) continue;
      e.height += std::abs(g.y - c.y);
      e.forward += std::abs(g.z - c.z);
      ++e.compared;
    }
  if (e.compared) e.height /= double(e.compared), e.forward /= double(e.compared);
  return e;
}

TEST(ProportionFit, PutsShortArmsHandsAtTheGesturesHeightAndForwardDistance) {
  const GltfCharacter ch = stylised_mannequin();
  const BoundRetargetMap map = detected(ch);
  const RetargetResult fitted = retarget_with(ch, map, ProportionMode::kAuto);
  const RetargetResult copied = retarget_with(ch, map, ProportionMode::kOff);
  ASSERT_TRUE(fitted.proportions.has_value());
  EXPECT_FALSE(copied.proportions.has_value());
  const ProportionReport& r = *fitted.proportions;
  EXPECT_TRUE(r.applied);
  // The mannequin's arm is 0.53 m for 0.32 m of shoulders: 1.66, here 1.16.
  EXPECT_NEAR(r.character_arm_ratio, 1.66 * kArmScale, 0.01);
  EXPECT_GT(std::abs(r.character_arm_ratio / r.source_arm_ratio - 1.0), kProportionTolerance);

  const Wrists generated = generated_wrists(test::generated_take());
  const double reach = r.character_arm_ratio;
  const IntentError with = intent_error(generated, character_wrists(ch.skeleton, map, fitted), reach);
  const IntentError without = intent_error(generated, character_wrists(ch.skeleton, map, copied), reach);
  std::printf("stylised mannequin: %s\n", r.text().c_str());
  std::printf("height error %.4f fitted, %.4f copied; forward %.4f fitted, %.4f copied (shoulder widths, %lld hands)\n",
              with.height, without.height, with.forward, without.forward, static_cast<long long>(with.compared));
  ASSERT_GT(with.compared, int64_t(generated.size()));  // most hands are within reach
  // Measured: below 0.0001 (the solve is exact where the arm reaches). The
  // bound leaves room for this test's unit, the shoulders' distance in each
  // frame, which a shrug changes by a few percent against the fit's.
  EXPECT_LT(with.height, 0.02);
  EXPECT_LT(with.forward, 0.02);
  // Copied directions: 0.069 and 0.215 (hands high and near the shoulders).
  EXPECT_GT(without.height, 0.05);
  EXPECT_GT(without.forward, 0.15);
  EXPECT_GT(r.frames_moved, r.frames / 2);
  EXPECT_GT(r.mean_shift, 0.1);
}

TEST(ProportionFit, TurnsOnlyTheUpperArmsAndForearms) {
  const GltfCharacter ch = stylised_mannequin();
  const BoundRetargetMap map = detected(ch);
  const RetargetResult fitted = retarget_with(ch, map, ProportionMode::kOn);
  const RetargetResult copied = retarget_with(ch, map, ProportionMode::kOff);
  const int moved[4] = {map[B::kLeftUpperArm], map[B::kLeftLowerArm], map[B::kRightUpperArm], map[B::kRightLowerArm]};
  for (int64_t f = 0; f < fitted.frames; ++f)
    for (int j = 0; j < fitted.joints; ++j) {
      if (std::find(std::begin(moved), std::end(moved), j) != std::end(moved)) continue;
      EXPECT_LT(test::degrees_between(fitted.rotation(f, j), copied.rotation(f, j)), 1e-4)
          << ch.skeleton.joints[size_t(j)].name << " frame " << f;
    }
}

TEST(ProportionFit, LeavesTheMannequinAsItWasUnderAuto) {
  for (bool with_mesh : {true, false}) {
    const GltfCharacter ch = default_character(with_mesh);
    const BoundRetargetMap map = detected(ch);
    const RetargetResult automatic = retarget_with(ch, map, ProportionMode::kAuto);
    const RetargetResult off = retarget_with(ch, map, ProportionMode::kOff);
    ASSERT_TRUE(automatic.proportions.has_value());
    EXPECT_FALSE(automatic.proportions->applied);
    EXPECT_LT(std::abs(automatic.proportions->character_arm_ratio / automatic.proportions->source_arm_ratio - 1.0),
              kProportionTolerance);
    EXPECT_EQ(automatic.rotations, off.rotations);
    EXPECT_LE(test::check_directions(test::generated_take(), ch.skeleton, map, automatic).worst_degrees, 3.0);
    std::printf("mannequin: %s\n", automatic.proportions->text().c_str());
  }
}

// The realistic characters (Mixamo's Michelle, Ready Player Me) are left as
// they were; the Quaternius superhero's arms are 0.71 of the generated
// skeleton's for its shoulders, a game character's, and are fitted.
TEST(ProportionFit, LeavesTheRealisticThirdPartyCharactersAndFitsTheSuperhero) {
  C2G2_ASSETS_OR_SKIP(assets);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(assets + "/characters/" + c.name + "/" + c.file);
    const BoundRetargetMap map = bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name);
    const RetargetResult automatic = retarget_with(ch, map, ProportionMode::kAuto);
    ASSERT_TRUE(automatic.proportions.has_value()) << c.name;
    const bool stylised = std::string(c.name) == "quaternius_superhero_male";
    EXPECT_EQ(automatic.proportions->applied, stylised) << c.name;
    const RetargetResult copied = retarget_with(ch, map, ProportionMode::kOff);
    if (!stylised) EXPECT_EQ(automatic.rotations, copied.rotations) << c.name;
    const ProportionReport forced = *retarget_with(ch, map, ProportionMode::kOn).proportions;
    std::printf("%s: %s; on: hands moved mean %.3f, max %.3f shoulder widths\n", c.name,
                automatic.proportions->text().c_str(), forced.mean_shift, forced.max_shift);
    if (!stylised) continue;
    const Wrists generated = generated_wrists(test::generated_take());
    const double reach = automatic.proportions->character_arm_ratio;
    const IntentError with = intent_error(generated, character_wrists(ch.skeleton, map, automatic), reach);
    const IntentError without = intent_error(generated, character_wrists(ch.skeleton, map, copied), reach);
    std::printf("%s: height error %.4f fitted, %.4f copied; forward %.4f fitted, %.4f copied (%lld hands)\n", c.name,
                with.height, without.height, with.forward, without.forward, static_cast<long long>(with.compared));
    EXPECT_LT(with.height, 0.02) << c.name;
    EXPECT_LT(with.forward, 0.02) << c.name;
    EXPECT_GT(without.forward, 0.1) << c.name;
  }
}

TEST(ProportionFit, MovesAsSmoothlyAsTheGesture) {
  const GltfCharacter ch = stylised_mannequin();
  const BoundRetargetMap map = detected(ch);
  const Wrists generated = generated_wrists(test::generated_take());
  const Wrists fitted = character_wrists(ch.skeleton, map, retarget_with(ch, map, ProportionMode::kOn));
  double generated_step = 0.0, fitted_step = 0.0;
  for (size_t f = 1; f < generated.size(); ++f)
    for (size_t s = 0; s < 2; ++s) {
      generated_step = std::max(generated_step, glm::length(generated[f][s] - generated[f - 1][s]));
      fitted_step = std::max(fitted_step, glm::length(fitted[f][s] - fitted[f - 1][s]));
    }
  std::printf("largest wrist step per frame: generated %.4f, fitted %.4f shoulder widths\n", generated_step, fitted_step);
  // The fitted wrist follows the generated one or a point of its reach
  // nearest to it, so it never jumps further than the gesture does.
  EXPECT_LE(fitted_step, generated_step * 1.05);
}

TEST(ProportionFit, TheBodyCorrectionStillKeepsTheHandsOut) {
  const GltfCharacter ch = stylised_mannequin();
  const BoundRetargetMap map = detected(ch);
  const RetargetResult r = retarget_with(ch, map, ProportionMode::kOn, true);
  ASSERT_TRUE(r.proportions && r.proportions->applied && r.body_correction);
  const BodyCapsules body = fit_body_capsules(ch, map);
  std::vector<double> depths;
  for (int64_t f = 0; f < r.frames; ++f) depths.push_back(body_overlap_depth(ch.skeleton, body, r, f));
  std::sort(depths.begin(), depths.end());
  std::printf("stylised mannequin: %s\n", r.body_correction->text().c_str());
  EXPECT_EQ(depths[size_t(0.95 * double(depths.size() - 1))], 0.0);
  EXPECT_LE(depths.back(), 0.01);
}

TEST(ProportionFit, ModeNamesRoundTrip) {
  for (const auto& [name, mode] : proportion_mode_names()) EXPECT_EQ(proportion_mode_name(mode), name);
  EXPECT_EQ(proportion_mode_names().size(), 3u);
}

}  // namespace
}  // namespace c2g2
