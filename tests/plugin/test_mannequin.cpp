// The built-in mannequin: a valid skinned glTF humanoid that every part of
// the plugin accepts without a map.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "gltf/gltf_animation_export.h"
#include "gltf_validator.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

TEST(Mannequin, IsAHumanoidInTPoseFacingPlusZWithFullHands) {
  const GltfCharacter ch = default_character();
  EXPECT_TRUE(ch.skinned);
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  // Every VRM bone but eyes and jaw is found by name.
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const auto bone = static_cast<B>(b);
    if (bone == B::kLeftEye || bone == B::kRightEye || bone == B::kJaw) continue;
    EXPECT_GE(map.joint[size_t(b)], 0) << humanoid_bone_name(bone);
  }
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
  ch.skeleton.rest_pose(rot, pos);
  EXPECT_NEAR(pos[size_t(map[B::kHead])].y, 1.55, 0.05);
  EXPECT_GT(pos[size_t(map[B::kLeftHand])].x, 0.6);  // the character's left is +x
  EXPECT_LT(pos[size_t(map[B::kRightHand])].x, -0.6);
  EXPECT_GT(pos[size_t(map[B::kLeftThumbProximal])].z, pos[size_t(map[B::kLeftLittleProximal])].z);  // palms down
  EXPECT_GT(map.character_frame[2].z, 0.99);
  EXPECT_EQ(map.metres_per_unit, 1.0);
  // Without a mesh: the same joints, nothing else.
  const GltfCharacter bare = default_character(false);
  EXPECT_FALSE(bare.skinned);
  EXPECT_EQ(bare.skeleton.names(), ch.skeleton.names());
  EXPECT_FALSE(bare.document.json.contains("meshes"));
}

TEST(Mannequin, RetargetsTheGeneratedTakeWithin3Degrees) {
  const GltfCharacter ch = default_character();
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  const RetargetResult r = retarget(source_drivers(test::generated_take()), ch.skeleton, map);
  const test::DirectionCheck check = test::check_directions(test::generated_take(), ch.skeleton, map, r);
  EXPECT_EQ(check.segments, 30);
  EXPECT_LE(check.worst_degrees, 3.0) << check.worst_what;
}

TEST(Mannequin, PalmsTurnWithTheGeneratedFingerBases) {
  const GltfCharacter ch = default_character();
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  const Motion& take = test::generated_take();
  const RetargetResult r = retarget(source_drivers(take), ch.skeleton, map);
  const std::vector<float> joints = take.joint_positions();
  auto ted = [&](int64_t f, const std::string& n) { return map.character_frame * test::ted_joint(take, joints, f, n); };
  // Across the palm (index base to little-finger base), seen along the hand:
  // the character's and the generated one agree wherever the generated one
  // is well off the hand's axis (elsewhere the twist fades out by design).
  double worst = 0;
  int compared = 0;
  for (int64_t f = 0; f < r.frames; ++f) {
    const std::vector<glm::dvec3> pos = test::world_positions(ch.skeleton, r, f);
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      const glm::dvec3 hand = glm::normalize(ted(f, s + "_middle_1") - ted(f, s + "_wrist"));
      const glm::dvec3 gen = ted(f, s + "_index_1") - ted(f, s + "_pinky_1");
      const glm::dvec3 across = gen - glm::dot(gen, hand) * hand;
      if (glm::length(across) < 0.5 * glm::length(gen)) continue;
      const B index = s == "left" ? B::kLeftIndexProximal : B::kRightIndexProximal;
      const B little = s == "left" ? B::kLeftLittleProximal : B::kRightLittleProximal;
      const glm::dvec3 got = pos[size_t(map[index])] - pos[size_t(map[little])];
      worst = std::max(worst, test::degrees_between(across, got - glm::dot(got, hand) * hand));
      ++compared;
    }
  }
  EXPECT_GT(compared, r.frames);
  EXPECT_LE(worst, 3.0);
}

TEST(Mannequin, RestCorrectionsTurnTheGeneratedDirection) {
  const GltfCharacter ch = default_character();
  RetargetMap m = detect_retarget_map(ch.skeleton);
  m.rest_corrections_deg[B::kLeftUpperArm] = {0, 30, 0};
  const BoundRetargetMap map = bind_retarget_map(m, ch.skeleton, nullptr, "mannequin");
  const Motion& take = test::generated_take();
  const RetargetResult r = retarget(source_drivers(take), ch.skeleton, map);
  const std::vector<float> joints = take.joint_positions();
  const glm::dquat turn = glm::angleAxis(glm::radians(30.0), glm::dvec3(0, 1, 0));  // about the character's up
  double worst = 0;
  for (int64_t f = 0; f < r.frames; ++f) {
    auto ted = [&](const char* n) { return test::ted_joint(take, joints, f, n); };
    const glm::dvec3 expected = map.character_frame * (turn * (ted("left_elbow") - ted("left_shoulder")));
    const std::vector<glm::dvec3> pos = test::world_positions(ch.skeleton, r, f);
    worst = std::max(worst, test::degrees_between(expected, pos[size_t(map[B::kLeftLowerArm])] - pos[size_t(map[B::kLeftUpperArm])]));
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Mannequin, RealLengthMotionIsFollowedWithin3DegreesToo) {
  const GltfCharacter ch = default_character();
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  const Motion& real = test::generated_take_real_length();
  ASSERT_EQ(real.representation, DirRepresentation::kRealLength);
  const test::DirectionCheck check = test::check_directions(real, ch.skeleton, map, retarget(source_drivers(real), ch.skeleton, map));
  EXPECT_EQ(check.segments, 30);
  EXPECT_LE(check.worst_degrees, 3.0) << check.worst_what;
}

TEST(Mannequin, TedGestureMotionDrivesTheSameArmsAndHead) {
  // The take's joints in TED Gesture's axes (TED Expressive turned 180° about
  // y: x → −x, z → −z), with head_top above the ears' midpoint.
  const Motion& take = test::generated_take();
  const SkeletonSpec& ex = take.spec();
  const SkeletonSpec& ge = skeleton_spec(SkeletonKind::kTedGesture);
  const std::vector<float> joints = take.joint_positions();
  std::vector<float> gesture_joints;
  for (int64_t f = 0; f < take.frames; ++f) {
    auto at = [&](const std::string& n) {
      const float* p = joints.data() + (size_t(f) * size_t(ex.joint_count()) + size_t(ex.joint_index(n))) * 3;
      return glm::dvec3(-p[0], p[1], -p[2]);
    };
    const glm::dvec3 ears = 0.5 * (at("left_ear") + at("right_ear"));
    for (const std::string& n : ge.joint_names) {
      const glm::dvec3 p = n == "head_top" ? ears + 0.12 * glm::normalize(ears - at("neck")) : at(n);
      gesture_joints.insert(gesture_joints.end(), {float(p.x), float(p.y), float(p.z)});
    }
  }
  Motion g;
  g.skeleton = SkeletonKind::kTedGesture;
  g.representation = DirRepresentation::kRealLength;
  g.frames = take.frames;
  g.dirs = joints_to_dir_vec(ge, gesture_joints.data(), take.frames);
  const GltfCharacter ch = default_character();
  const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
  const RetargetResult from_gesture = retarget(source_drivers(g), ch.skeleton, map);
  const RetargetResult from_expressive = retarget(source_drivers(take), ch.skeleton, map);
  // Same arm directions on the character, so the axes and sides agree.
  double worst = 0;
  for (int64_t f = 0; f < take.frames; ++f) {
    const std::vector<glm::dvec3> a = test::world_positions(ch.skeleton, from_gesture, f);
    const std::vector<glm::dvec3> b = test::world_positions(ch.skeleton, from_expressive, f);
    for (auto [from, to] : {std::pair{B::kLeftUpperArm, B::kLeftLowerArm}, {B::kLeftLowerArm, B::kLeftHand},
                            {B::kRightUpperArm, B::kRightLowerArm}, {B::kRightLowerArm, B::kRightHand}, {B::kUpperChest, B::kNeck}})
      worst = std::max(worst, test::degrees_between(a[size_t(map[to])] - a[size_t(map[from])], b[size_t(map[to])] - b[size_t(map[from])]));
  }
  EXPECT_LT(worst, 1e-3);
  // TED Gesture has no fingers: the hands follow the forearms and stay open.
  EXPECT_FALSE(from_gesture.rotation_animated[size_t(map[B::kLeftIndexProximal])]);
}

TEST(Mannequin, AnimatedAndSkeletonOnlyExportsPassTheKhronosValidator) {
  C2G2_GLTF_VALIDATOR_OR_SKIP();
  const std::string dir = test::temp_dir("mannequin");
  for (bool with_mesh : {true, false}) {
    const GltfCharacter ch = default_character(with_mesh);
    const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin");
    GltfDocument doc = ch.document;
    add_animation(doc, ch.skeleton, retarget(source_drivers(test::generated_take()), ch.skeleton, map));
    for (const char* ext : {".glb", ".gltf"}) {
      const std::string path = dir + "/mannequin" + (with_mesh ? "" : "_skeleton") + ext;
      write_gltf_document(path, doc);
      const nlohmann::json report = test::gltf_validator_report(path);
      ASSERT_FALSE(report.is_null());
      EXPECT_EQ(report["issues"]["numErrors"].get<int>(), 0) << path << report["issues"].dump(1);
      EXPECT_EQ(report["issues"]["numWarnings"].get<int>(), 0) << path << report["issues"].dump(1);
      EXPECT_EQ(report["info"]["animationCount"].get<int>(), 1);
      if (with_mesh) EXPECT_EQ(report["info"]["hasSkins"].get<bool>(), true);
    }
  }
}

}  // namespace
}  // namespace c2g2
