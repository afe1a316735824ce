#include "retarget/retarget_map.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <set>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"

namespace c2g2 {
namespace {

using json = nlohmann::json;

const char* const kTwistNames[] = {"rest", "elbow_plane", "palm", "half_palm", "shoulders", "face"};

[[noreturn]] void bad(const std::string& label, const std::string& where, const std::string& problem) {
  fail(ErrorCode::kParse, label + ": " + where + ": " + problem);
}

std::string text_field(const json& doc, const char* key, const std::string& label, bool required) {
  if (!doc.contains(key)) {
    if (required) bad(label, key, "missing");
    return {};
  }
  if (!doc[key].is_string()) bad(label, key, "must be a string");
  return doc[key].get<std::string>();
}

HumanoidBone bone_field(const std::string& name, const std::string& label, const std::string& where) {
  const auto bone = find_humanoid_bone(name);
  if (!bone) bad(label, where, "'" + name + "' is not a VRM 1.0 humanoid bone name");
  return *bone;
}

std::optional<glm::dvec3> axis_field(const json& doc, const char* key, const std::string& label) {
  const std::string v = text_field(doc, key, label, false);
  if (v.empty() || v == "auto") return std::nullopt;
  if (v.size() != 2 || (v[0] != '+' && v[0] != '-') || v[1] < 'x' || v[1] > 'z')
    bad(label, key, "must be \"auto\" or one of +x -x +y -y +z -z, got \"" + v + "\"");
  glm::dvec3 a(0.0);
  a[v[1] - 'x'] = v[0] == '+' ? 1.0 : -1.0;
  return a;
}

}  // namespace

const char* twist_source_name(TwistSource source) { return kTwistNames[static_cast<int>(source)]; }

TwistSource default_twist_source(HumanoidBone bone) {
  switch (bone) {
    case HumanoidBone::kSpine:
    case HumanoidBone::kChest:
    case HumanoidBone::kUpperChest: return TwistSource::kShoulders;
    case HumanoidBone::kNeck:
    case HumanoidBone::kHead: return TwistSource::kFace;
    case HumanoidBone::kLeftUpperArm:
    case HumanoidBone::kRightUpperArm: return TwistSource::kElbowPlane;
    case HumanoidBone::kLeftLowerArm:
    case HumanoidBone::kRightLowerArm: return TwistSource::kHalfPalm;
    case HumanoidBone::kLeftHand:
    case HumanoidBone::kRightHand: return TwistSource::kPalm;
    default: return TwistSource::kRest;
  }
}

RetargetMap parse_retarget_map(const json& doc, const std::string& label) {
  if (!doc.is_object()) bad(label, "document", "must be a JSON object");
  static const std::set<std::string> known = {"format", "format_version", "name", "description", "naming", "units", "up",
                                              "forward", "bones", "bones_from_extension", "rest_corrections", "twist", "ignore"};
  for (const auto& item : doc.items())
    if (!known.count(item.key())) bad(label, item.key(), "unknown field");
  if (text_field(doc, "format", label, true) != "c2g2-retarget-map") bad(label, "format", "must be \"c2g2-retarget-map\"");
  if (!doc.contains("format_version") || !doc["format_version"].is_number_integer())
    bad(label, "format_version", "missing or not an integer");
  if (doc["format_version"].get<int64_t>() != 1)
    bad(label, "format_version", std::to_string(doc["format_version"].get<int64_t>()) + " is not supported (this SDK reads 1)");
  RetargetMap map;
  map.name = text_field(doc, "name", label, true);
  if (map.name.empty()) bad(label, "name", "must not be empty");
  map.description = text_field(doc, "description", label, false);
  if (doc.contains("naming")) {
    const json& n = doc["naming"];
    if (!n.is_object()) bad(label, "naming", "must be an object");
    for (const auto& item : n.items())
      if (item.key() != "convention" && item.key() != "prefix") bad(label, "naming." + item.key(), "unknown field");
    map.convention = text_field(n, "convention", label + ": naming", false);
    map.prefix = text_field(n, "prefix", label + ": naming", false);
  }
  const std::string units = text_field(doc, "units", label, false);
  if (units == "m") map.metres_per_unit = 1.0;
  else if (units == "cm") map.metres_per_unit = 0.01;
  else if (units == "mm") map.metres_per_unit = 0.001;
  else if (units == "in") map.metres_per_unit = 0.0254;
  else if (!units.empty() && units != "auto") bad(label, "units", "must be one of auto, m, cm, mm, in");
  map.up = axis_field(doc, "up", label);
  map.forward = axis_field(doc, "forward", label);
  if (map.up.has_value() != map.forward.has_value()) bad(label, "up/forward", "give both axes or neither");
  if (map.up && std::abs(glm::dot(*map.up, *map.forward)) > 0.5) bad(label, "up/forward", "must be perpendicular");
  map.bones_from_extension = text_field(doc, "bones_from_extension", label, false);
  if (!map.bones_from_extension.empty() && map.bones_from_extension != "VRMC_vrm" && map.bones_from_extension != "VRM")
    bad(label, "bones_from_extension", "must be \"VRMC_vrm\" or \"VRM\"");
  if (doc.contains("bones")) {
    if (!doc["bones"].is_object()) bad(label, "bones", "must be an object of VRM bone name → joint name");
    std::set<std::string> joints;
    for (const auto& item : doc["bones"].items()) {
      const std::string where = "bones." + item.key();
      const HumanoidBone bone = bone_field(item.key(), label, where);
      if (!item.value().is_string() || item.value().get<std::string>().empty()) bad(label, where, "must be a joint name");
      if (!joints.insert(item.value().get<std::string>()).second)
        bad(label, where, "joint '" + item.value().get<std::string>() + "' is mapped to two bones");
      map.bones[bone] = item.value().get<std::string>();
    }
  }
  if (map.bones.empty() && map.bones_from_extension.empty())
    bad(label, "bones", "a map needs bones or bones_from_extension");
  if (doc.contains("rest_corrections")) {
    if (!doc["rest_corrections"].is_object()) bad(label, "rest_corrections", "must be an object");
    for (const auto& item : doc["rest_corrections"].items()) {
      const std::string where = "rest_corrections." + item.key();
      const HumanoidBone bone = bone_field(item.key(), label, where);
      const json& v = item.value();
      if (!v.is_object() || !v.contains("rotate_deg") || v.size() != 1 || !v["rotate_deg"].is_array() ||
          v["rotate_deg"].size() != 3)
        bad(label, where, "must be {\"rotate_deg\": [x, y, z]}");
      glm::dvec3 e;
      for (int i = 0; i < 3; ++i) {
        if (!v["rotate_deg"][size_t(i)].is_number()) bad(label, where + ".rotate_deg", "must hold numbers");
        e[i] = v["rotate_deg"][size_t(i)].get<double>();
        if (!std::isfinite(e[i]) || std::abs(e[i]) > 360) bad(label, where + ".rotate_deg", "angles must lie in [-360, 360]");
      }
      map.rest_corrections_deg[bone] = e;
    }
  }
  if (doc.contains("twist")) {
    if (!doc["twist"].is_object()) bad(label, "twist", "must be an object");
    for (const auto& item : doc["twist"].items()) {
      const std::string where = "twist." + item.key();
      const HumanoidBone bone = bone_field(item.key(), label, where);
      const std::string v = item.value().is_string() ? item.value().get<std::string>() : "";
      bool found = false;
      for (int i = 0; i < 6; ++i)
        if (v == kTwistNames[i]) {
          map.twist[bone] = static_cast<TwistSource>(i);
          found = true;
        }
      if (!found) bad(label, where, "must be one of rest, elbow_plane, palm, half_palm, shoulders, face");
    }
  }
  if (doc.contains("ignore")) {
    if (!doc["ignore"].is_array()) bad(label, "ignore", "must be an array of VRM bone names");
    for (size_t i = 0; i < doc["ignore"].size(); ++i) {
      const std::string where = "ignore[" + std::to_string(i) + "]";
      if (!doc["ignore"][i].is_string()) bad(label, where, "must be a VRM bone name");
      map.ignore.push_back(bone_field(doc["ignore"][i].get<std::string>(), label, where));
    }
  }
  return map;
}

RetargetMap read_retarget_map(const std::string& path) {
  const std::string text = read_file(path, RetargetMap::kMaxFileBytes);
  RetargetMap map = parse_retarget_map(parse_json_document(text, path), path);
  map.source = path;
  return map;
}

}  // namespace c2g2
