// Binding a retarget map to one character: bones resolved to joints, the
// character's frame (left, up, forward in scene axes) and units, and a
// report of what matched. detect_retarget_map() builds a map from the
// skeleton's structure (rig_structure.h: hips, spine, arms, hands and fingers
// by topology and rest-pose geometry) and its joint names (aliases of the
// common rig families, side tokens such as _l / .L / Left / a leading l,
// namespace and rig prefixes such as mixamorig:, DEF-, CC_Base_, J_Bip_),
// names confirming or breaking ties; the map carries a MapDetection saying
// what was decided, why, and how sure it is.
#pragma once

#include <array>
#include <glm/mat3x3.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/retarget_map.h"

namespace c2g2 {

enum class DetectionBasis { kName, kStructure, kBoth };
const char* detection_basis_name(DetectionBasis basis);  // "name", "structure", "both"

struct DetectedBone {
  HumanoidBone bone = HumanoidBone::kHips;
  std::string joint;
  int joint_index = -1;
  DetectionBasis basis = DetectionBasis::kStructure;
  std::string why;
};

// What detect_retarget_map decided and why.
struct MapDetection {
  static constexpr const char* kFormat = "c2g2-retarget-detection";
  double confidence = 0.0;  // 0..1
  std::string method;       // "names and structure", "structure alone", "names alone"
  bool names_read = false;  // some joint names read as humanoid bones
  int joint_count = 0;      // of the skeleton it was detected on
  std::vector<DetectedBone> bones;  // humanoid order
  std::vector<std::string> conflicts;  // where names and structure disagreed, and what was kept
  std::vector<std::string> notes;      // decisions about the whole rig
  int count(DetectionBasis basis) const;
  std::string summary() const;  // one line: method, confidence, counts
  std::string text() const;     // every bone, conflict and note, one a line
  // assets_schema/retarget_detection.schema.json
  nlohmann::ordered_json to_json() const;
};

struct RetargetReport {
  static constexpr const char* kFormat = "c2g2-retarget-report";
  std::string map_name;
  std::string map_from;  // "detected", "preset", "file"
  std::shared_ptr<const MapDetection> detection;  // detected maps only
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
  // No hand joint on that side: the hand is the forearm's joint.
  bool hand_folded(bool left) const;
  // The joint a folded hand's forearm aims at: the middle finger's base, else
  // the first finger base mapped; -1 when the hand is not folded or has none.
  int folded_forearm_end(bool left) const;
};

// `gltf_json` is the character's glTF JSON (for maps that read the VRM
// extensions; may be null otherwise). Throws kInvalidArgument naming the
// character when the humanoid core (hips, upper and lower arms, hands) is not
// found, when left and right are swapped, or when the axes are degenerate.
BoundRetargetMap bind_retarget_map(const RetargetMap& map, const CharacterSkeleton& skeleton,
                                   const nlohmann::ordered_json* gltf_json, const std::string& label);

// Never throws for a skeleton that validates; a map that misses the humanoid
// core is refused by bind_retarget_map, naming what is missing.
RetargetMap detect_retarget_map(const CharacterSkeleton& skeleton);

// The report file of `c2g2 retarget --report` (assets_schema/retarget_report.schema.json).
nlohmann::ordered_json retarget_report_json(const BoundRetargetMap& map, const std::string& character);

}  // namespace c2g2
