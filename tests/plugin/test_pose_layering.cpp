// Body-part masks and blending onto the rest pose or onto an existing clip.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "gltf/gltf_character.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "retarget/pose_layering.h"
#include "retarget/retarget_presets.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

double turn_degrees(const glm::dquat& a, const glm::dquat& b) {
  return 2 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) * 180 / M_PI;
}

struct Rig {
  GltfCharacter character = default_character();
  BoundRetargetMap map = bind_retarget_map(detect_retarget_map(character.skeleton), character.skeleton, nullptr, "mannequin");
  SourceDrivers drivers = source_drivers(test::generated_take());
};

// Largest turn of a joint away from its rest rotation over the take.
double largest_turn_from_rest(const Rig& s, const RetargetResult& r, int joint) {
  double worst = 0;
  for (int64_t f = 0; f < r.frames; ++f)
    worst = std::max(worst, turn_degrees(r.rotation(f, joint), s.character.skeleton.joints[size_t(joint)].rotation));
  return worst;
}

TEST(PoseLayering, MasksAnimateTheirBodyPartsOnly) {
  const Rig s;
  struct Case {
    const char* mask;
    std::vector<B> moving, still;
  };
  const std::vector<Case> cases = {
      {"full", {B::kSpine, B::kHead, B::kLeftUpperArm, B::kRightIndexProximal}, {B::kHips, B::kLeftUpperLeg}},
      {"upper", {B::kChest, B::kNeck, B::kRightLowerArm, B::kLeftThumbProximal}, {B::kHips, B::kRightLowerLeg}},
      {"arms", {B::kLeftUpperArm, B::kRightHand, B::kLeftMiddleIntermediate}, {B::kSpine, B::kHead}},
      {"hands", {B::kLeftHand, B::kRightIndexProximal}, {B::kLeftUpperArm, B::kLeftLowerArm, B::kHead}},
      {"head", {B::kNeck, B::kHead}, {B::kLeftUpperArm, B::kUpperChest}},
  };
  for (const Case& c : cases) {
    RetargetOptions o;
    o.mask = c.mask;
    const RetargetResult r = retarget(s.drivers, s.character.skeleton, s.map, o);
    for (B b : c.moving) {
      EXPECT_GT(largest_turn_from_rest(s, r, s.map[b]), 2.0) << c.mask << " " << humanoid_bone_name(b);
      EXPECT_TRUE(r.rotation_animated[size_t(s.map[b])]) << c.mask << " " << humanoid_bone_name(b);
    }
    for (B b : c.still) {
      EXPECT_LT(largest_turn_from_rest(s, r, s.map[b]), 1e-9) << c.mask << " " << humanoid_bone_name(b);
      EXPECT_FALSE(r.rotation_animated[size_t(s.map[b])]) << c.mask << " " << humanoid_bone_name(b);
    }
  }
  RetargetOptions bad;
  bad.mask = "legs";
  EXPECT_THROW(retarget(s.drivers, s.character.skeleton, s.map, bad), Error);
  bad.mask = "full";
  bad.weight = 1.5;
  EXPECT_THROW(retarget(s.drivers, s.character.skeleton, s.map, bad), Error);
}

TEST(PoseLayering, AWeightBlendsBetweenTheBaseAndTheGesture) {
  const Rig s;
  const RetargetResult full = retarget(s.drivers, s.character.skeleton, s.map);
  RetargetOptions half;
  half.weight = 0.5;
  const RetargetResult r = retarget(s.drivers, s.character.skeleton, s.map, half);
  const int arm = s.map[B::kLeftUpperArm];
  for (int64_t f = 0; f < r.frames; ++f) {
    const glm::dquat rest = s.character.skeleton.joints[size_t(arm)].rotation;
    // Halfway in angle, on the same great circle.
    EXPECT_NEAR(turn_degrees(r.rotation(f, arm), rest), 0.5 * turn_degrees(full.rotation(f, arm), rest), 1e-6);
    EXPECT_NEAR(turn_degrees(r.rotation(f, arm), full.rotation(f, arm)), 0.5 * turn_degrees(full.rotation(f, arm), rest), 1e-6);
  }
}

// Layers the generated take over `base` (a clip of `ch`) with the upper-body
// mask: legs and hips follow the clip exactly, the hips' translation
// included, and the arms follow the generated directions in the frame of the
// moving hips. Returns the largest turn of the hips from their rest, degrees.
double expect_gestures_ride_on(const GltfCharacter& ch, const BoundRetargetMap& map, const GltfClip& base) {
  RetargetOptions o;
  o.mask = "upper";
  o.base_clip = &base;
  const Motion& take = test::generated_take();
  const RetargetResult r = retarget(source_drivers(take), ch.skeleton, map, o);
  std::vector<glm::dquat> rot = ch.skeleton.rest_rotations();
  std::vector<glm::dvec3> tr;
  for (const CharacterJoint& j : ch.skeleton.joints) tr.push_back(j.translation);
  const int hips = map[B::kHips], knee = map[B::kLeftLowerLeg];
  EXPECT_TRUE(r.translation_animated[size_t(hips)]);
  EXPECT_TRUE(r.rotation_animated[size_t(knee)]);
  double hips_travel = 0;
  for (int64_t f = 0; f < r.frames; f += 7) {
    std::vector<glm::dquat> fr = rot;
    std::vector<glm::dvec3> ft = tr;
    sample_clip(base, double(f) / 15.0, fr, ft);
    EXPECT_LT(turn_degrees(r.rotation(f, knee), fr[size_t(knee)]), 1e-9);
    EXPECT_LT(glm::length(r.translation(f, hips) - ft[size_t(hips)]), 1e-9);
    hips_travel = std::max(hips_travel, glm::length(ft[size_t(hips)] - tr[size_t(hips)]));
  }
  EXPECT_GT(hips_travel, 0.0) << "the base clip does not move the hips";
  std::vector<glm::dquat> rest_rot, world_rot;
  std::vector<glm::dvec3> rest_pos;
  ch.skeleton.rest_pose(rest_rot, rest_pos);
  const std::vector<float> joints = take.joint_positions();
  auto ted = [&](int64_t f, const char* n) { return test::ted_joint(take, joints, f, n); };
  double worst = 0, hips_turn_worst = 0;
  for (int64_t f = 0; f < r.frames; ++f) {
    const std::vector<glm::dvec3> pos = test::world_positions(ch.skeleton, r, f, &world_rot);
    const glm::dquat hips_turn = world_rot[size_t(hips)] * glm::inverse(rest_rot[size_t(hips)]);
    hips_turn_worst = std::max(hips_turn_worst, turn_degrees(hips_turn, glm::dquat(1, 0, 0, 0)));
    const glm::dvec3 expected = hips_turn * (map.character_frame * (ted(f, "left_wrist") - ted(f, "left_elbow")));
    worst = std::max(worst, test::degrees_between(expected, pos[size_t(map[B::kLeftHand])] - pos[size_t(map[B::kLeftLowerArm])]));
  }
  EXPECT_LE(worst, 3.0);
  return hips_turn_worst;
}

// A clip made here for the mannequin: the hips sway, bob and turn, the left
// knee bends, over 2 s.
GltfClip mannequin_sway(const GltfCharacter& ch, const BoundRetargetMap& map) {
  GltfClip clip;
  clip.name = "Sway";
  ClipChannel hips_move, hips_turn, knee;
  hips_move.joint = hips_turn.joint = map[B::kHips];
  knee.joint = map[B::kLeftLowerLeg];
  hips_move.path = ClipChannel::Path::kTranslation;
  const glm::dvec3 hips_rest = ch.skeleton.joints[size_t(map[B::kHips])].translation;
  const glm::dquat hips_rest_rot = ch.skeleton.joints[size_t(map[B::kHips])].rotation;
  const glm::dquat knee_rest = ch.skeleton.joints[size_t(map[B::kLeftLowerLeg])].rotation;
  auto push_quat = [](ClipChannel& c, const glm::dquat& q) {
    for (double v : {q.x, q.y, q.z, q.w}) c.values.push_back(float(v));
  };
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.25 * k, phase = 2 * M_PI * t / 2.0;
    for (ClipChannel* c : {&hips_move, &hips_turn, &knee}) c->times.push_back(float(t));
    const glm::dvec3 p = hips_rest + glm::dvec3(0.08 * std::sin(phase), 0.03 * std::sin(2 * phase), 0.0);
    for (double v : {p.x, p.y, p.z}) hips_move.values.push_back(float(v));
    push_quat(hips_turn, glm::angleAxis(glm::radians(25.0) * std::sin(phase), glm::dvec3(0, 1, 0)) * hips_rest_rot);
    push_quat(knee, glm::angleAxis(glm::radians(30.0) * (1 - std::cos(phase)), glm::dvec3(1, 0, 0)) * knee_rest);
  }
  clip.channels = {hips_move, hips_turn, knee};
  clip.duration = 2.0;
  return clip;
}

TEST(PoseLayering, GesturesLayerOverAClipAndRideOnItsHips) {
  const Rig s;
  const double hips_turn = expect_gestures_ride_on(s.character, s.map, mannequin_sway(s.character, s.map));
  EXPECT_GT(hips_turn, 10.0) << "the clip should turn the hips";
}

TEST(PoseLayering, GesturesLayerOverAThirdPartyCharactersDanceAndRideOnItsHips) {
  C2G2_ASSETS_OR_SKIP(assets);
  const GltfCharacter ch = read_gltf_character(assets + "/characters/mixamo_michelle/Michelle.glb");
  const BoundRetargetMap map = bind_retarget_map(retarget_preset("mixamo"), ch.skeleton, &ch.document.json, "michelle");
  expect_gestures_ride_on(ch, map, find_clip(ch.clips, "SambaDance", "michelle"));
}

}  // namespace
}  // namespace c2g2
