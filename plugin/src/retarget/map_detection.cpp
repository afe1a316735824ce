#include "retarget/map_detection.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <set>

#include "core/error.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string strip_namespace(const std::string& name) {
  const size_t colon = name.rfind(':');
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

// A joint name split into words: separators, camelCase and letter/digit
// boundaries; lower case; numbers without leading zeros.
std::vector<std::string> words(const std::string& raw) {
  const std::string name = strip_namespace(raw);
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (cur.empty()) return;
    if (std::isdigit(uint8_t(cur[0]))) {
      size_t z = 0;
      while (z + 1 < cur.size() && cur[z] == '0') ++z;
      cur = cur.substr(z);
    }
    out.push_back(lower(cur));
    cur.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = uint8_t(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!cur.empty()) {
      const unsigned char p = uint8_t(cur.back());
      const bool camel = std::isupper(c) && std::islower(p);
      const bool digit_edge = bool(std::isdigit(c)) != bool(std::isdigit(p));
      if (camel || digit_edge) flush();
    }
    cur += char(c);
  }
  flush();
  return out;
}

enum class Side { kNone, kLeft, kRight };

struct NameKey {
  Side side = Side::kNone;
  std::string key;  // remaining words joined, rig prefixes dropped
};

NameKey name_key(const std::string& name) {
  static const std::set<std::string> noise = {"j", "bip", "bip01", "c", "def", "mixamorig", "armature", "jnt", "joint", "bone", "b"};
  NameKey out;
  for (const std::string& w : words(name)) {
    if (w == "left" || w == "l") {
      out.side = Side::kLeft;
    } else if (w == "right" || w == "r") {
      out.side = Side::kRight;
    } else if (!noise.count(w)) {
      out.key += w;
    }
  }
  // "lefthand" written without a case change.
  for (const auto& [prefix, side] : {std::pair<const char*, Side>{"left", Side::kLeft}, {"right", Side::kRight}})
    if (out.side == Side::kNone && out.key.rfind(prefix, 0) == 0 && out.key.size() > std::strlen(prefix)) {
      out.side = side;
      out.key = out.key.substr(std::strlen(prefix));
    }
  return out;
}

struct Alias {
  B left, right;  // the same bone for unsided ones
  std::vector<const char*> keys;
};

const std::vector<Alias>& aliases() {
  static const std::vector<Alias> a = {
      {B::kHips, B::kHips, {"hips", "hip", "pelvis"}},
      {B::kNeck, B::kNeck, {"neck", "neck1"}},
      {B::kHead, B::kHead, {"head"}},
      {B::kJaw, B::kJaw, {"jaw"}},
      {B::kLeftEye, B::kRightEye, {"eye"}},
      {B::kLeftShoulder, B::kRightShoulder, {"shoulder", "clavicle", "collar", "collarbone"}},
      {B::kLeftUpperArm, B::kRightUpperArm, {"arm", "upperarm", "uparm"}},
      {B::kLeftLowerArm, B::kRightLowerArm, {"forearm", "lowerarm", "elbow", "loarm"}},
      {B::kLeftHand, B::kRightHand, {"hand", "wrist"}},
      {B::kLeftUpperLeg, B::kRightUpperLeg, {"upleg", "upperleg", "thigh"}},
      {B::kLeftLowerLeg, B::kRightLowerLeg, {"leg", "lowerleg", "calf", "shin", "knee"}},
      {B::kLeftFoot, B::kRightFoot, {"foot", "ankle"}},
      {B::kLeftToes, B::kRightToes, {"toebase", "toe", "toes", "ball"}},
  };
  return a;
}

bool is_ancestor(const CharacterSkeleton& s, int ancestor, int joint) {
  for (int j = s.joints[size_t(joint)].parent; j >= 0; j = s.joints[size_t(j)].parent)
    if (j == ancestor) return true;
  return false;
}

int depth(const CharacterSkeleton& s, int joint) {
  int d = 0;
  for (int j = s.joints[size_t(joint)].parent; j >= 0; j = s.joints[size_t(j)].parent) ++d;
  return d;
}

// Joint index for a map's joint name: exact, then ignoring namespace, then
// ignoring case.
int resolve(const CharacterSkeleton& s, const std::string& name) {
  if (auto j = s.find(name)) return *j;
  const std::string bare = strip_namespace(name);
  for (bool ignore_case : {false, true})
    for (int i = 0; i < s.joint_count(); ++i) {
      const std::string n = strip_namespace(s.joints[size_t(i)].name);
      if (ignore_case ? lower(n) == lower(bare) : n == bare) return i;
    }
  return -1;
}

std::string vec_text(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
  return buf;
}

// Bones from a VRM extension, keyed by node index.
std::map<B, int> extension_bones(const nlohmann::ordered_json* gltf, const std::string& ext, const std::string& label) {
  if (!gltf || !gltf->contains("extensions") || !(*gltf)["extensions"].contains(ext))
    fail(ErrorCode::kInvalidArgument, label + ": the map reads the " + ext + " extension, which the file does not have");
  const auto& humanoid = (*gltf)["extensions"][ext].value("humanoid", nlohmann::ordered_json::object());
  std::map<B, int> out;
  auto add = [&](std::string name, const nlohmann::ordered_json& node) {
    if (ext == "VRM") {  // 0.x thumbs are one joint further out than 1.0's names say
      for (const char* side : {"left", "right"}) {
        const std::string s = side;
        if (name == s + "ThumbProximal") name = s + "ThumbMetacarpal";
        else if (name == s + "ThumbIntermediate") name = s + "ThumbProximal";
      }
    }
    const auto bone = find_humanoid_bone(name);
    if (bone && node.is_number_integer()) out[*bone] = node.get<int>();
  };
  const auto& bones = humanoid.value("humanBones", nlohmann::ordered_json());
  if (ext == "VRMC_vrm" && bones.is_object()) {
    for (const auto& item : bones.items()) add(item.key(), item.value().value("node", nlohmann::ordered_json()));
  } else if (ext == "VRM" && bones.is_array()) {
    for (const auto& b : bones) add(b.value("bone", std::string()), b.value("node", nlohmann::ordered_json()));
  }
  if (out.empty()) fail(ErrorCode::kInvalidArgument, label + ": the " + ext + " extension lists no humanoid bones");
  return out;
}

}  // namespace

std::string RetargetReport::text() const {
  std::string out = "retarget map: " + map_name + "\n";
  out += "matched " + std::to_string(matched.size()) + " bones:";
  for (const auto& [bone, joint] : matched) out += " " + bone + "=" + joint;
  out += "\nmissing bones (kept at rest):";
  for (const std::string& b : missing_bones) out += " " + b;
  if (missing_bones.empty()) out += " none";
  out += "\njoints not mapped (kept at rest): " + std::to_string(unused_joints.size());
  for (const std::string& n : notes) out += "\nnote: " + n;
  return out + "\n";
}

RetargetMap detect_retarget_map(const CharacterSkeleton& s) {
  RetargetMap map;
  map.name = "auto";
  map.convention = "auto";
  map.description = "detected from joint names";
  std::vector<NameKey> keys;
  for (const CharacterJoint& j : s.joints) keys.push_back(name_key(j.name));
  for (const Alias& a : aliases()) {
    for (const char* k : a.keys) {
      for (int i = 0; i < s.joint_count(); ++i) {
        const NameKey& nk = keys[size_t(i)];
        if (nk.key != k) continue;
        const bool sided = a.left != a.right;
        if (sided && nk.side == Side::kNone) continue;
        const B bone = !sided || nk.side == Side::kLeft ? a.left : a.right;
        if (!map.bones.count(bone)) map.bones[bone] = s.joints[size_t(i)].name;
      }
    }
  }
  auto joint_of = [&](B b) { return map.bones.count(b) ? s.find(map.bones[b]).value_or(-1) : -1; };
  // The spine: the joints between the hips and the neck (or the shoulders'
  // common parent) are spine, chest, ..., upperChest.
  const int hips = joint_of(B::kHips);
  int top = joint_of(B::kNeck);
  if (top < 0 && joint_of(B::kLeftShoulder) >= 0) top = s.joints[size_t(joint_of(B::kLeftShoulder))].parent;
  if (hips >= 0 && top >= 0 && is_ancestor(s, hips, top)) {
    std::vector<int> chain;
    for (int j = top == joint_of(B::kNeck) ? s.joints[size_t(top)].parent : top; j >= 0 && j != hips; j = s.joints[size_t(j)].parent)
      chain.insert(chain.begin(), j);
    if (!chain.empty()) map.bones[B::kSpine] = s.joints[size_t(chain.front())].name;
    if (chain.size() >= 2) map.bones[B::kChest] = s.joints[size_t(chain[1])].name;
    if (chain.size() >= 3) map.bones[B::kUpperChest] = s.joints[size_t(chain.back())].name;
  }
  // Fingers: under each hand, chains named thumb/index/middle/ring/pinky|little;
  // the first three joints of each (metacarpals and tips left out).
  const char* finger_words[5][2] = {{"thumb", "thumb"}, {"index", "index"}, {"middle", "middle"}, {"ring", "ring"}, {"pinky", "little"}};
  for (bool left : {true, false}) {
    const int hand = joint_of(left ? B::kLeftHand : B::kRightHand);
    if (hand < 0) continue;
    const std::vector<HumanoidBone> bones = finger_bones(left);
    for (int f = 0; f < 5; ++f) {
      std::vector<int> chain;
      for (int i = 0; i < s.joint_count(); ++i) {
        const std::string& k = keys[size_t(i)].key;
        if (!is_ancestor(s, hand, i)) continue;
        if (k.find(finger_words[f][0]) == std::string::npos && k.find(finger_words[f][1]) == std::string::npos) continue;
        // Metacarpals of the four fingers (UE5) have no TED bone; the
        // thumb's metacarpal is its first joint (VRM thumbMetacarpal).
        if ((f > 0 && k.find("metacarpal") != std::string::npos) || k.find("leaf") != std::string::npos ||
            k.find("end") != std::string::npos || k.find("tip") != std::string::npos || k.find("nub") != std::string::npos)
          continue;
        chain.push_back(i);
      }
      std::stable_sort(chain.begin(), chain.end(), [&](int a, int b) { return depth(s, a) < depth(s, b); });
      for (size_t k = 0; k < chain.size() && k < 3; ++k) map.bones[bones[size_t(f * 3) + k]] = s.joints[size_t(chain[k])].name;
    }
  }
  map.ignore = {B::kLeftEye, B::kRightEye, B::kJaw};
  return map;
}

BoundRetargetMap bind_retarget_map(const RetargetMap& map, const CharacterSkeleton& s,
                                   const nlohmann::ordered_json* gltf_json, const std::string& label) {
  BoundRetargetMap out;
  out.joint.fill(-1);
  out.ignored.fill(false);
  out.rest_correction_deg.fill(glm::dvec3(0.0));
  RetargetReport& report = out.report;
  report.map_name = map.name;
  if (!map.bones_from_extension.empty()) {
    for (const auto& [bone, node] : extension_bones(gltf_json, map.bones_from_extension, label))
      for (int i = 0; i < s.joint_count(); ++i)
        if (s.joints[size_t(i)].node == node) out.joint[size_t(bone)] = i;
  } else {
    for (const auto& [bone, name] : map.bones) out.joint[size_t(bone)] = resolve(s, map.prefix + name);
  }
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const auto bone = static_cast<B>(b);
    out.twist[size_t(b)] = map.twist.count(bone) ? map.twist.at(bone) : default_twist_source(bone);
    if (map.rest_corrections_deg.count(bone)) out.rest_correction_deg[size_t(b)] = map.rest_corrections_deg.at(bone);
    if (out.joint[size_t(b)] >= 0) report.matched.emplace_back(humanoid_bone_name(bone), s.joints[size_t(out.joint[size_t(b)])].name);
    else report.missing_bones.push_back(humanoid_bone_name(bone));
  }
  for (B b : map.ignore) out.ignored[size_t(b)] = true;
  std::vector<char> used(static_cast<size_t>(s.joint_count()), 0);
  for (int j : out.joint)
    if (j >= 0) used[size_t(j)] = 1;
  for (int i = 0; i < s.joint_count(); ++i)
    if (!used[size_t(i)]) report.unused_joints.push_back(s.joints[size_t(i)].name);

  std::vector<std::string> core_missing;
  for (B b : {B::kHips, B::kLeftUpperArm, B::kLeftLowerArm, B::kLeftHand, B::kRightUpperArm, B::kRightLowerArm, B::kRightHand})
    if (out[b] < 0) core_missing.push_back(humanoid_bone_name(b));
  if (!core_missing.empty()) {
    std::string names;
    for (int i = 0; i < std::min(12, s.joint_count()); ++i) names += (i ? ", " : "") + s.joints[size_t(i)].name;
    if (s.joint_count() > 12) names += ", ...";
    std::string missing;
    for (const std::string& m : core_missing) missing += (missing.empty() ? "" : ", ") + m;
    fail(ErrorCode::kInvalidArgument, label + ": no humanoid skeleton found with map '" + map.name + "'" +
                                          (map.source.empty() ? "" : " (" + map.source + ")") + ": missing " + missing +
                                          " (joints: " + names + "); pass --map FILE or --preset NAME");
  }

  // The character frame from the rest pose.
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
  s.rest_pose(rot, pos);
  auto at = [&](B b) { return pos[size_t(out[b])]; };
  const int head_like = out[B::kHead] >= 0 ? out[B::kHead] : out[B::kNeck] >= 0 ? out[B::kNeck] : out[B::kUpperChest];
  glm::dvec3 left = at(B::kLeftUpperArm) - at(B::kRightUpperArm);
  glm::dvec3 up = head_like >= 0 ? pos[size_t(head_like)] - at(B::kHips) : glm::dvec3(0.0);
  if (glm::length(left) < 1e-9 || glm::length(up) < 1e-9 || glm::length(glm::cross(left, up)) < 0.2 * glm::length(left) * glm::length(up))
    fail(ErrorCode::kInvalidArgument, label + ": the rest pose is degenerate: the shoulders and the hips-to-head line do not span a plane");
  glm::dvec3 forward = glm::normalize(glm::cross(left, up));
  if (map.up) {
    const glm::dvec3 map_forward = *map.forward;
    if (glm::dot(map_forward, forward) < 0)
      fail(ErrorCode::kInvalidArgument, label + ": left and right look swapped: with up " + vec_text(*map.up) + " and forward " +
                                            vec_text(map_forward) + " the bone mapped as leftUpperArm lies on the character's right");
    up = *map.up;
    forward = map_forward;
    report.notes.push_back("axes from the map: up " + vec_text(up) + ", forward " + vec_text(forward));
  } else {
    // Toes point forward: a second opinion on which way the character faces.
    const int toe = out[B::kLeftToes], foot = out[B::kLeftFoot];
    if (toe >= 0 && foot >= 0) {
      const glm::dvec3 t = pos[size_t(toe)] - pos[size_t(foot)];
      if (glm::dot(t, forward) < -0.5 * glm::length(t))
        fail(ErrorCode::kInvalidArgument, label + ": left and right look swapped: the toes point backwards for the side named left");
    }
    up = glm::normalize(up - glm::dot(up, forward) * forward);
    report.notes.push_back("axes from the skeleton: up " + vec_text(up) + ", forward " + vec_text(forward));
  }
  left = glm::cross(up, forward);
  out.character_frame = glm::dmat3(left, up, forward);
  // Units from the height of the head above the lowest joint.
  if (map.metres_per_unit) {
    out.metres_per_unit = *map.metres_per_unit;
  } else {
    double lo = 1e300, hi = -1e300;
    for (const glm::dvec3& p : pos) {
      lo = std::min(lo, glm::dot(p, up));
      hi = std::max(hi, glm::dot(p, up));
    }
    const double height = hi - lo;
    out.metres_per_unit = height > 300 ? 0.001 : height > 20 ? 0.01 : 1.0;
    char buf[128];
    std::snprintf(buf, sizeof buf, "units from the height (%.3g scene units): %s", height,
                  out.metres_per_unit == 1.0 ? "metres" : out.metres_per_unit == 0.01 ? "centimetres" : "millimetres");
    report.notes.push_back(buf);
  }
  return out;
}

}  // namespace c2g2
