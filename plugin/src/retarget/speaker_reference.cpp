#include "retarget/speaker_reference.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/limits.h"
#include "retarget/humanoid_bones.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

// The character joint standing for a TED joint: TED's shoulder is where the
// upper arm starts, its wrist where the hand starts; finger joints 1-3 are
// the finger's three humanoid bones (thumb: metacarpal, proximal, distal).
std::optional<B> humanoid_joint(const std::string& ted_joint) {
  if (ted_joint == "spine") return B::kSpine;
  if (ted_joint == "neck") return B::kNeck;
  if (ted_joint == "head_top") return B::kHead;
  for (bool left : {true, false}) {
    const std::string side = left ? "left_" : "right_";
    if (ted_joint.rfind(side, 0) != 0) continue;
    const std::string part = ted_joint.substr(side.size());
    if (part == "shoulder") return left ? B::kLeftUpperArm : B::kRightUpperArm;
    if (part == "elbow") return left ? B::kLeftLowerArm : B::kRightLowerArm;
    if (part == "wrist") return left ? B::kLeftHand : B::kRightHand;
    const char* fingers[5] = {"thumb", "index", "middle", "ring", "pinky"};
    for (int f = 0; f < 5; ++f)
      for (int k = 1; k <= 3; ++k)
        if (part == std::string(fingers[f]) + "_" + std::to_string(k)) return finger_bones(left)[size_t(3 * f + k - 1)];
  }
  return std::nullopt;
}

}  // namespace

std::vector<float> character_speaker_reference(const CharacterSkeleton& skeleton, const BoundRetargetMap& map,
                                               const SkeletonSpec& spec, const std::vector<float>& mean_dir_vec,
                                               bool normalize) {
  const size_t bones = spec.bones.size();
  if (mean_dir_vec.size() != bones * 3)
    fail(ErrorCode::kInvalidArgument, "the mean pose has " + std::to_string(mean_dir_vec.size()) + " values, " +
                                          spec.name + " needs " + std::to_string(bones * 3));
  std::vector<glm::dquat> rotations;
  std::vector<glm::dvec3> positions;
  skeleton.rest_pose(rotations, positions);
  auto joint_of = [&](int ted_joint) -> int {
    const auto bone = humanoid_joint(spec.joint_names[size_t(ted_joint)]);
    return bone ? map[*bone] : -1;
  };
  std::vector<double> length(bones, -1.0);
  double measured = 0, canonical_of_measured = 0, canonical = 0;
  for (size_t b = 0; b < bones; ++b) {
    const Bone& bone = spec.bones[b];
    canonical += bone.length;
    const int from = joint_of(bone.parent), to = joint_of(bone.child);
    if (from < 0 || to < 0 || from == to) continue;
    const double l = glm::length(positions[size_t(to)] - positions[size_t(from)]);
    if (!(l > 1e-9) || !std::isfinite(l)) continue;
    length[b] = l;
    measured += l;
    canonical_of_measured += bone.length;
  }
  if (canonical_of_measured == 0)
    fail(ErrorCode::kInvalidArgument, "no bone of " + spec.name + " could be measured on the character");
  const double size = measured / canonical_of_measured;  // character units per reconstruction unit
  for (size_t b = 0; b < bones; ++b)
    if (length[b] < 0) length[b] = spec.bones[b].length * size;
  double total = 0;
  for (double l : length) total += l;
  const double scale = normalize ? canonical / total : 1.0;
  std::vector<float> out(bones * 3);
  for (size_t b = 0; b < bones; ++b) {
    // A reference this long would be refused by the session; say why here,
    // before the float conversion of an absurd length.
    if (!(length[b] * scale <= kMaxBoneLength))
      fail(ErrorCode::kInvalidArgument, "the character's " + spec.joint_names[size_t(spec.bones[b].parent)] + " → " +
                                            spec.joint_names[size_t(spec.bones[b].child)] + " bone is " +
                                            std::to_string(length[b] * scale) +
                                            " scene units long, more than a speaker bone's limit of " +
                                            std::to_string(int(kMaxBoneLength)) +
                                            " m (a character in centimetres needs normalize)");
    glm::dvec3 dir(mean_dir_vec[3 * b], mean_dir_vec[3 * b + 1], mean_dir_vec[3 * b + 2]);
    dir = glm::length(dir) > 1e-9 ? glm::normalize(dir) : glm::dvec3(0, 1, 0);
    for (int k = 0; k < 3; ++k) out[3 * b + size_t(k)] = static_cast<float>(dir[k] * length[b] * scale);
  }
  return out;
}

}  // namespace c2g2
