#include "retarget/humanoid_bones.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;
using P = BodyPart;

const HumanoidBoneInfo kBones[kHumanoidBoneCount] = {
    {"hips", B::kCount, P::kTorso, true},
    {"spine", B::kHips, P::kTorso, true},
    {"chest", B::kSpine, P::kTorso, false},
    {"upperChest", B::kChest, P::kTorso, false},
    {"neck", B::kUpperChest, P::kHead, false},
    {"head", B::kNeck, P::kHead, true},
    {"leftEye", B::kHead, P::kHead, false},
    {"rightEye", B::kHead, P::kHead, false},
    {"jaw", B::kHead, P::kHead, false},
    {"leftUpperLeg", B::kHips, P::kLeg, true},
    {"leftLowerLeg", B::kLeftUpperLeg, P::kLeg, true},
    {"leftFoot", B::kLeftLowerLeg, P::kLeg, true},
    {"leftToes", B::kLeftFoot, P::kLeg, false},
    {"rightUpperLeg", B::kHips, P::kLeg, true},
    {"rightLowerLeg", B::kRightUpperLeg, P::kLeg, true},
    {"rightFoot", B::kRightLowerLeg, P::kLeg, true},
    {"rightToes", B::kRightFoot, P::kLeg, false},
    {"leftShoulder", B::kUpperChest, P::kArm, false},
    {"leftUpperArm", B::kLeftShoulder, P::kArm, true},
    {"leftLowerArm", B::kLeftUpperArm, P::kArm, true},
    {"leftHand", B::kLeftLowerArm, P::kHand, true},
    {"rightShoulder", B::kUpperChest, P::kArm, false},
    {"rightUpperArm", B::kRightShoulder, P::kArm, true},
    {"rightLowerArm", B::kRightUpperArm, P::kArm, true},
    {"rightHand", B::kRightLowerArm, P::kHand, true},
    {"leftThumbMetacarpal", B::kLeftHand, P::kHand, false},
    {"leftThumbProximal", B::kLeftThumbMetacarpal, P::kHand, false},
    {"leftThumbDistal", B::kLeftThumbProximal, P::kHand, false},
    {"leftIndexProximal", B::kLeftHand, P::kHand, false},
    {"leftIndexIntermediate", B::kLeftIndexProximal, P::kHand, false},
    {"leftIndexDistal", B::kLeftIndexIntermediate, P::kHand, false},
    {"leftMiddleProximal", B::kLeftHand, P::kHand, false},
    {"leftMiddleIntermediate", B::kLeftMiddleProximal, P::kHand, false},
    {"leftMiddleDistal", B::kLeftMiddleIntermediate, P::kHand, false},
    {"leftRingProximal", B::kLeftHand, P::kHand, false},
    {"leftRingIntermediate", B::kLeftRingProximal, P::kHand, false},
    {"leftRingDistal", B::kLeftRingIntermediate, P::kHand, false},
    {"leftLittleProximal", B::kLeftHand, P::kHand, false},
    {"leftLittleIntermediate", B::kLeftLittleProximal, P::kHand, false},
    {"leftLittleDistal", B::kLeftLittleIntermediate, P::kHand, false},
    {"rightThumbMetacarpal", B::kRightHand, P::kHand, false},
    {"rightThumbProximal", B::kRightThumbMetacarpal, P::kHand, false},
    {"rightThumbDistal", B::kRightThumbProximal, P::kHand, false},
    {"rightIndexProximal", B::kRightHand, P::kHand, false},
    {"rightIndexIntermediate", B::kRightIndexProximal, P::kHand, false},
    {"rightIndexDistal", B::kRightIndexIntermediate, P::kHand, false},
    {"rightMiddleProximal", B::kRightHand, P::kHand, false},
    {"rightMiddleIntermediate", B::kRightMiddleProximal, P::kHand, false},
    {"rightMiddleDistal", B::kRightMiddleIntermediate, P::kHand, false},
    {"rightRingProximal", B::kRightHand, P::kHand, false},
    {"rightRingIntermediate", B::kRightRingProximal, P::kHand, false},
    {"rightRingDistal", B::kRightRingIntermediate, P::kHand, false},
    {"rightLittleProximal", B::kRightHand, P::kHand, false},
    {"rightLittleIntermediate", B::kRightLittleProximal, P::kHand, false},
    {"rightLittleDistal", B::kRightLittleIntermediate, P::kHand, false},
};

}  // namespace

const HumanoidBoneInfo& humanoid_bone_info(HumanoidBone bone) { return kBones[static_cast<int>(bone)]; }

std::optional<HumanoidBone> find_humanoid_bone(const std::string& vrm_name) {
  for (int i = 0; i < kHumanoidBoneCount; ++i)
    if (vrm_name == kBones[i].name) return static_cast<HumanoidBone>(i);
  return std::nullopt;
}

bool is_left_bone(HumanoidBone bone) {
  const std::string name = kBones[static_cast<int>(bone)].name;
  return name.rfind("left", 0) == 0;
}

HumanoidBone mirrored_bone(HumanoidBone bone) {
  std::string name = kBones[static_cast<int>(bone)].name;
  if (name.rfind("left", 0) == 0) name = "right" + name.substr(4);
  else if (name.rfind("right", 0) == 0) name = "left" + name.substr(5);
  return *find_humanoid_bone(name);
}

std::vector<HumanoidBone> finger_bones(bool left) {
  const int first = static_cast<int>(left ? B::kLeftThumbMetacarpal : B::kRightThumbMetacarpal);
  std::vector<HumanoidBone> out;
  for (int i = first; i < first + 15; ++i) out.push_back(static_cast<HumanoidBone>(i));
  return out;
}

std::optional<std::vector<HumanoidBone>> mask_bones(const std::string& mask) {
  std::vector<HumanoidBone> out;
  for (int i = 0; i < kHumanoidBoneCount; ++i) {
    const auto bone = static_cast<HumanoidBone>(i);
    const BodyPart part = kBones[i].part;
    const bool in = mask == "full"    ? true
                    : mask == "upper" ? part != P::kLeg && bone != B::kHips
                    : mask == "arms"  ? part == P::kArm || part == P::kHand
                    : mask == "hands" ? part == P::kHand
                    : mask == "head"  ? part == P::kHead
                                      : false;
    if (in) out.push_back(bone);
  }
  if (out.empty()) return std::nullopt;
  return out;
}

const char* known_mask_names() { return "full, upper, arms, hands, head"; }

}  // namespace c2g2

