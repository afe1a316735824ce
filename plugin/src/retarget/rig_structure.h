// A humanoid found in a skeleton by its shape alone: the two arms and the two
// legs as mirrored sibling chains, the hips where the legs and the spine
// branch, the spine up to where the arms branch, the neck and head above it,
// the hands above the finger chains and the fingers by count and order. Joint
// names play no part here except to keep twist / roll helpers out of the
// main limb joints; map_detection.cpp sets names against this result.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/humanoid_bones.h"

namespace c2g2 {

// Which region of the humanoid a joint lies in.
enum class RigPart : uint8_t { kTorso, kHead, kLeftArm, kRightArm, kLeftHand, kRightHand, kLeftLeg, kRightLeg };

struct RigStructure {
  bool found = false;   // a trunk and two arms were found
  std::string failure;  // why not, when !found
  std::array<int, kHumanoidBoneCount> joint;        // -1 where the structure names no joint
  std::array<std::string, kHumanoidBoneCount> why;  // the reason for each joint found
  std::vector<RigPart> part;                        // per joint
  std::vector<std::string> notes;                   // decisions about the whole rig
  double quality = 0.0;                             // 0..1: how plainly the shape reads as a humanoid
  std::array<bool, 2> hand_folded{{false, false}};  // left, right: no hand joint (fingers under the forearm)
  bool sides_from_default_facing = false;           // no toes, thumbs or face said which way it faces

  RigStructure() { joint.fill(-1); }
  // Left and right exchanged (bones and parts), for names that say the other way.
  void swap_sides();
};

// `helper[j]` non-zero: joint j is a twist / roll helper by its name, never a
// main limb joint (may be empty).
RigStructure find_rig_structure(const CharacterSkeleton& skeleton, const std::vector<char>& helper);

// The regions a bone's joint may lie in.
bool bone_fits_part(HumanoidBone bone, RigPart part);

}  // namespace c2g2
