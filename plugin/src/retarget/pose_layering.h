// Masks and blending: which joints take the generated rotations, and how
// much of them, over a base pose (the rest pose or an existing clip).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "gltf/gltf_clip.h"
#include "retarget/map_detection.h"

namespace c2g2 {

// Per joint: `weight` for joints mapped to a bone of the mask (and not
// ignored by the map), 0 elsewhere. Throws kInvalidArgument for an unknown
// mask or a weight outside [0, 1].
std::vector<double> mask_weights(const BoundRetargetMap& map, int joint_count, const std::string& mask, double weight);

// The base pose at frame times 0, 1/fps, ...: local rotations and
// translations, frames × joints.
void base_pose(const CharacterSkeleton& skeleton, const GltfClip* clip, int64_t frames, double fps,
               std::vector<glm::dquat>& rotations, std::vector<glm::dvec3>& translations);

// slerp(base, generated, weight) per joint, in place into `generated`.
void layer_rotations(const std::vector<glm::dquat>& base, const std::vector<double>& weights,
                     std::vector<glm::dquat>& generated);

// Makes each joint's quaternion sequence hemisphere-continuous (q and −q are
// the same rotation; interpolation needs neighbours on the same side). Frame
// 0 follows `before` (one rotation per joint, the frame before it) where
// given, and takes the hemisphere with w ≥ 0 otherwise.
void make_continuous(std::vector<glm::dquat>& rotations, int64_t frames, int joints,
                     const std::vector<glm::dquat>* before = nullptr);

}  // namespace c2g2
