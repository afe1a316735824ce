// Binding a retarget map to one character: bones resolved to joints, the
// character's frame (left, up, forward in scene axes) and units, and a
// report of what matched. detect_retarget_map() builds a map from joint names
// alone (aliases, side tokens such as _l / .L / Left, namespace prefixes such
// as mixamorig:, the spine chain and fingers found by hierarchy).
#pragma once

#include <array>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/retarget_map.h"

namespace c2g2 {

struct RetargetReport {
  std::string map_name;
  std::vector<std::pair<std::string, std::string>> matched;  // VRM bone, joint
  std::vector<std::string> missing_bones;   // VRM bones the character lacks (or the map left out)
  std::vector<std::string> unused_joints;   // joints no bone maps to
  std::vector<std::string> notes;           // axes, units, fallbacks
  std::string text() const;                 // human-readable, one item a line
};

struct BoundRetargetMap {
  std::array<int, kHumanoidBoneCount> joint;  // skeleton joint, -1 when absent
  // Columns: the character's left, up and forward in scene axes (rest pose).
  glm::dmat3 character_frame{1.0};
  double metres_per_unit = 1.0;
  std::array<TwistSource, kHumanoidBoneCount> twist;
  std::array<glm::dvec3, kHumanoidBoneCount> rest_correction_deg;
  std::array<bool, kHumanoidBoneCount> ignored;
  RetargetReport report;

  int operator[](HumanoidBone b) const { return joint[static_cast<size_t>(b)]; }
};

// `gltf_json` is the character's glTF JSON (for maps that read the VRM
// extensions; may be null otherwise). Throws kInvalidArgument naming the
// character when the humanoid core (hips, upper and lower arms, hands) is not
// found, when left and right are swapped, or when the axes are degenerate.
BoundRetargetMap bind_retarget_map(const RetargetMap& map, const CharacterSkeleton& skeleton,
                                   const nlohmann::ordered_json* gltf_json, const std::string& label);

RetargetMap detect_retarget_map(const CharacterSkeleton& skeleton);

}  // namespace c2g2
