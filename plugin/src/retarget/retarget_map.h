// Retarget maps: how the canonical humanoid (VRM 1.0 bone names) is found in
// a target skeleton, and the target's conventions. File format:
// docs/retargeting.md, schema assets_schema/retarget_map.schema.json,
// presets in assets_schema/retarget_maps/ (compiled in, see retarget_presets.h).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "retarget/humanoid_bones.h"

namespace c2g2 {

struct MapDetection;

// Where a bone's rotation about its own axis comes from.
enum class TwistSource {
  kRest,        // swing only: the twist the parent hands down is kept
  kElbowPlane,  // upper arms: the elbow bends in the plane of the generated arm
  kPalm,        // hands: the palm plane from the finger bases
  kHalfPalm,    // forearms: half of the palm's twist, so the wrist does not wrap
  kShoulders,   // spine: the line between the shoulders
  kFace,        // neck and head: nose, eyes and ears
};
const char* twist_source_name(TwistSource source);

struct RetargetMap {
  static constexpr uint64_t kMaxFileBytes = uint64_t(1) << 20;

  std::string name;
  std::string source;  // the file (or buffer label) it was read from; empty for presets and detected maps
  std::string description;
  std::string convention;  // informative: "mixamo", "unreal", "vrm", "auto", ...
  std::string prefix;      // prepended to every joint name in `bones`
  std::optional<double> metres_per_unit;  // of the character's scene; nullopt: from its height
  std::optional<glm::dvec3> up, forward;  // scene axes; nullopt: from the skeleton
  std::map<HumanoidBone, std::string> bones;
  // "VRMC_vrm" (VRM 1.0) or "VRM" (VRM 0.x): bones come from the file's own
  // humanoid extension instead of `bones`.
  std::string bones_from_extension;
  // Extra rotation of the generated direction, XYZ Euler degrees in the
  // character frame (x left, y up, z forward), for rigs whose bone does not
  // point the anatomical way.
  std::map<HumanoidBone, glm::dvec3> rest_corrections_deg;
  std::map<HumanoidBone, TwistSource> twist;  // overrides of the defaults
  std::vector<HumanoidBone> ignore;           // never animated
  // Set by detect_retarget_map: what it decided and why. A detected map also
  // finds joints by index on the skeleton it was detected on (whose names
  // may be empty or repeated).
  std::shared_ptr<const MapDetection> detection;
};

// The built-in twist source of a bone.
TwistSource default_twist_source(HumanoidBone bone);

// Throws kParse "<label>: <where>: <problem>" for anything the schema would
// reject and for what it cannot express (unknown bone names, up parallel to
// forward, a bone listed twice).
RetargetMap parse_retarget_map(const nlohmann::json& doc, const std::string& label);
RetargetMap read_retarget_map(const std::string& path);

}  // namespace c2g2
