// The canonical humanoid every retarget map maps from: the VRM 1.0 human
// bones (VRMC_vrm humanoid), with the parent each bone has in that
// specification and the body part the masks select.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

enum class BodyPart { kTorso, kHead, kArm, kHand, kLeg };

enum class HumanoidBone {
  kHips, kSpine, kChest, kUpperChest, kNeck, kHead, kLeftEye, kRightEye, kJaw,
  kLeftUpperLeg, kLeftLowerLeg, kLeftFoot, kLeftToes,
  kRightUpperLeg, kRightLowerLeg, kRightFoot, kRightToes,
  kLeftShoulder, kLeftUpperArm, kLeftLowerArm, kLeftHand,
  kRightShoulder, kRightUpperArm, kRightLowerArm, kRightHand,
  kLeftThumbMetacarpal, kLeftThumbProximal, kLeftThumbDistal,
  kLeftIndexProximal, kLeftIndexIntermediate, kLeftIndexDistal,
  kLeftMiddleProximal, kLeftMiddleIntermediate, kLeftMiddleDistal,
  kLeftRingProximal, kLeftRingIntermediate, kLeftRingDistal,
  kLeftLittleProximal, kLeftLittleIntermediate, kLeftLittleDistal,
  kRightThumbMetacarpal, kRightThumbProximal, kRightThumbDistal,
  kRightIndexProximal, kRightIndexIntermediate, kRightIndexDistal,
  kRightMiddleProximal, kRightMiddleIntermediate, kRightMiddleDistal,
  kRightRingProximal, kRightRingIntermediate, kRightRingDistal,
  kRightLittleProximal, kRightLittleIntermediate, kRightLittleDistal,
  kCount
};
constexpr int kHumanoidBoneCount = static_cast<int>(HumanoidBone::kCount);

struct HumanoidBoneInfo {
  const char* name;  // VRM 1.0 spelling, e.g. "leftUpperArm"
  HumanoidBone parent;  // kCount for hips
  BodyPart part;
  bool required;  // VRM 1.0 marks it required
};

const HumanoidBoneInfo& humanoid_bone_info(HumanoidBone bone);
inline const char* humanoid_bone_name(HumanoidBone bone) { return humanoid_bone_info(bone).name; }
std::optional<HumanoidBone> find_humanoid_bone(const std::string& vrm_name);
// The same bone on the other side (itself for centre bones).
HumanoidBone mirrored_bone(HumanoidBone bone);
// Whether a bone is on the character's left (false for centre and right bones).
bool is_left_bone(HumanoidBone bone);
// The finger bones of one hand (thumb first, proximal to distal).
std::vector<HumanoidBone> finger_bones(bool left);
// Mask names "full", "upper", "arms", "hands", "head" → bones; nullopt otherwise.
std::optional<std::vector<HumanoidBone>> mask_bones(const std::string& mask);
const char* known_mask_names();  // for messages

}  // namespace c2g2
