// How each bone of a character is driven, prepared once from its rest pose
// and map (the retargeter's plan), and the frames it works in. The pose
// capture reads the same plan backwards.
#pragma once

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/map_detection.h"
#include "retarget/source_drivers.h"

namespace c2g2 {

// How one bone is driven, prepared from the rest pose.
struct BoneRule {
  enum class Kind { kAim, kSpine, kNeck, kHead, kDistal };
  Kind rule = Kind::kAim;
  int joint = -1;
  Driver driver = Driver::kSpine;
  std::optional<Driver> secondary;  // the measured twist direction
  double twist = 0.0;
  glm::dvec3 aim_local{0.0};    // segment in the joint's local frame
  glm::dvec3 twist_local{0.0};  // secondary reference in the joint's local frame
  glm::dquat correction{1, 0, 0, 0};
  int source_joint = -1;        // kDistal: the intermediate it copies
  int chain_index = 0, chain_size = 1;  // kSpine
};

struct RetargetPlan {
  std::vector<std::optional<BoneRule>> by_joint;
  BoneRule spine;  // the aim and twist of the spine chain's top (upperChest → neck)
};

// `present`: the drivers the source skeleton provides (SourceDrivers::present).
RetargetPlan make_retarget_plan(const std::array<bool, kDriverCount>& present, const CharacterSkeleton& sk,
                                const BoundRetargetMap& map);

// The character frame (columns left, up, forward) as a world rotation in a
// pose: it rides on the hips, so gestures turn with a base clip's locomotion.
glm::dquat character_frame_at(const BoundRetargetMap& map, const glm::dquat& rest_hips, const glm::dquat& posed_hips);

// Orthonormal frame (left, up, forward) from a forward and a lateral direction.
glm::dmat3 face_frame(const glm::dvec3& forward, const glm::dvec3& lateral);

}  // namespace c2g2
