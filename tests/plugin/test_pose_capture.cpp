// Capturing a character's pose as TED directions (retarget/pose_capture.h):
// retargeting what it captures gives the pose back.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "retarget/humanoid_bones.h"
#include "retarget/pose_capture.h"
#include "retarget/source_drivers.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

struct Rig {
  GltfCharacter character = default_character(false);
  BoundRetargetMap map = bind_retarget_map(detect_retarget_map(character.skeleton), character.skeleton, nullptr, "mannequin");
};

std::vector<glm::dquat> frame_rotations(const RetargetResult& r, int64_t frame) {
  std::vector<glm::dquat> out;
  for (int j = 0; j < r.joints; ++j) out.push_back(r.rotation(frame, j));
  return out;
}

RetargetResult retarget_dirs(const Rig& rig, SkeletonKind kind, const std::vector<float>& dirs) {
  Motion pose;
  pose.skeleton = kind;
  pose.representation = DirRepresentation::kUnit;
  pose.frames = 1;
  pose.dirs = dirs;
  return retarget(source_drivers(pose), rig.character.skeleton, rig.map);
}

std::vector<glm::dquat> world(const Rig& rig, const RetargetResult& r, int64_t frame) {
  std::vector<glm::dquat> rotations;
  test::world_positions(rig.character.skeleton, r, frame, &rotations);
  return rotations;
}

// The worst joint (world rotations) over the frames of `take` retargeted,
// captured and retargeted again; the forearms apart: their roll is half the
// palm's turn about the forearm, and the palm's tilt along the hand is what a
// pose cannot show, so they keep within `forearm_limit_deg`.
std::pair<double, std::string> worst_round_trip(const Rig& rig, const Motion& take, SkeletonKind capture_as,
                                                double forearm_limit_deg, const std::vector<int>& skip_joints = {}) {
  const RetargetResult original = retarget(source_drivers(take), rig.character.skeleton, rig.map);
  std::pair<double, std::string> worst{0.0, ""};
  const int forearms[2] = {rig.map[B::kLeftLowerArm], rig.map[B::kRightLowerArm]};
  for (int64_t f = 0; f < take.frames; f += 7) {
    const std::vector<float> dirs = capture_pose(rig.character.skeleton, rig.map, capture_as, frame_rotations(original, f));
    EXPECT_EQ(dirs.size(), size_t(skeleton_spec(capture_as).dir_vec_width()));
    for (size_t i = 0; i < dirs.size(); i += 3)
      EXPECT_NEAR(glm::length(glm::dvec3(dirs[i], dirs[i + 1], dirs[i + 2])), 1.0, 1e-5);
    const std::vector<glm::dquat> want = world(rig, original, f), got = world(rig, retarget_dirs(rig, capture_as, dirs), 0);
    for (int j = 0; j < original.joints; ++j) {
      if (std::find(skip_joints.begin(), skip_joints.end(), j) != skip_joints.end()) continue;
      const bool forearm = j == forearms[0] || j == forearms[1];
      const double a = test::degrees_between(want[size_t(j)], got[size_t(j)]);
      EXPECT_LT(a, forearm_limit_deg) << rig.character.skeleton.joints[size_t(j)].name << " frame " << f;
      if (forearm) continue;
      if (a > worst.first) worst = {a, rig.character.skeleton.joints[size_t(j)].name + " frame " + std::to_string(f)};
    }
  }
  return worst;
}

TEST(PoseCapture, RetargetingTheCapturedPoseGivesThePoseBack) {
  const Rig rig;
  const auto worst = worst_round_trip(rig, test::generated_take(), SkeletonKind::kTedExpressive, 3.0);
  EXPECT_LT(worst.first, 0.05) << worst.second;
}

TEST(PoseCapture, TheCapturedDirectionsAreTheTakesWhereTheCharacterShowsThem) {
  const Rig rig;
  const Motion& take = test::generated_take();
  const RetargetResult original = retarget(source_drivers(take), rig.character.skeleton, rig.map);
  const SourceDrivers from_take = source_drivers(take);
  for (int64_t f : {int64_t(0), take.frames / 2, take.frames - 1}) {
    Motion captured;
    captured.skeleton = SkeletonKind::kTedExpressive;
    captured.representation = DirRepresentation::kUnit;
    captured.frames = 1;
    captured.dirs = capture_pose(rig.character.skeleton, rig.map, SkeletonKind::kTedExpressive, frame_rotations(original, f));
    const SourceDrivers back = source_drivers(captured);
    for (const Driver d : {Driver::kSpine, Driver::kLeftUpperArm, Driver::kRightForearm, Driver::kLeftHand,
                           Driver::kRightIndex1, Driver::kLeftThumb2})
      EXPECT_LT(test::degrees_between(back.at(0, d), from_take.at(f, d)), 0.05) << "driver " << int(d) << " frame " << f;
  }
}

TEST(PoseCapture, ARigWithoutFingersKeepsTheMeanHandTurnedWithTheHand) {
  Rig rig;
  for (const B b : finger_bones(true)) rig.map.ignored[size_t(b)] = true;
  for (const B b : finger_bones(false)) rig.map.ignored[size_t(b)] = true;
  std::vector<int> fingers;
  for (bool left : {true, false})
    for (const B b : finger_bones(left))
      if (rig.map[b] >= 0) fingers.push_back(rig.map[b]);
  const auto worst = worst_round_trip(rig, test::generated_take(), SkeletonKind::kTedExpressive, 3.0, fingers);
  EXPECT_LT(worst.first, 0.05) << worst.second;
}

TEST(PoseCapture, CapturesForTedGestureModelsToo) {
  const Rig rig;
  // A TED Gesture pose drives the spine, neck, head and arms; its round trip keeps them.
  Motion take;
  take.skeleton = SkeletonKind::kTedGesture;
  take.representation = DirRepresentation::kUnit;
  take.frames = 1;
  take.dirs = skeleton_spec(SkeletonKind::kTedGesture).mean_dir_vec;
  // Raise the left clavicle and upper arm (bones 3 and 4), as unit vectors.
  for (size_t bone : {3, 4}) {
    glm::vec3 v(take.dirs[3 * bone], take.dirs[3 * bone + 1] - 0.3f, take.dirs[3 * bone + 2]);
    v = glm::normalize(v);
    for (int k = 0; k < 3; ++k) take.dirs[3 * bone + size_t(k)] = v[k];
  }
  const auto worst = worst_round_trip(rig, take, SkeletonKind::kTedGesture, 0.05);
  EXPECT_LT(worst.first, 0.05) << worst.second;
}

}  // namespace
}  // namespace c2g2
