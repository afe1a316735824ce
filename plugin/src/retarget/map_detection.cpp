#include "retarget/map_detection.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <set>

#include "core/error.h"
#include "retarget/rig_structure.h"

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
  // Rig prefixes and filler words of the common families (VRoid J_Bip_C_,
  // Rigify DEF- / ORG- / MCH-, Character Creator CC_Base_, GENEA b_, ...).
  static const std::set<std::string> noise = {"j",   "bip", "bip01", "c",    "def",   "org", "mch", "mixamorig",
                                              "armature", "jnt", "joint", "bone", "b", "cc", "base", "bn"};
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

// A twist / roll / helper joint: never a main limb joint.
bool helper_key(const std::string& key) {
  for (const char* w : {"twist", "roll", "helper", "share", "corrective"})
    if (key.find(w) != std::string::npos) return true;
  return false;
}

struct Alias {
  B left, right;  // the same bone for unsided ones
  std::vector<const char*> keys;
};

// Keys (words joined, sides and prefixes dropped) of each bone in the rig
// families docs/retargeting.md lists.
const std::vector<Alias>& aliases() {
  static const std::vector<Alias> a = {
      {B::kHips, B::kHips, {"hips", "hip", "pelvis"}},
      {B::kUpperChest, B::kUpperChest, {"upperchest"}},
      {B::kNeck, B::kNeck, {"neck", "neck0", "neck1", "necklower", "necktwist1"}},
      {B::kHead, B::kHead, {"head"}},
      {B::kJaw, B::kJaw, {"jaw", "lowerjaw"}},
      {B::kLeftEye, B::kRightEye, {"eye"}},
      {B::kLeftShoulder, B::kRightShoulder, {"shoulder", "clavicle", "collar", "collarbone"}},
      {B::kLeftUpperArm, B::kRightUpperArm, {"arm", "upperarm", "uparm", "upperarm1", "shldrbend", "shldr"}},
      {B::kLeftLowerArm, B::kRightLowerArm, {"forearm", "lowerarm", "elbow", "loarm", "lowerarm1", "forearmbend"}},
      {B::kLeftHand, B::kRightHand, {"hand", "wrist"}},
      {B::kLeftUpperLeg, B::kRightUpperLeg, {"upleg", "upperleg", "thigh", "upperleg1", "thighbend"}},
      {B::kLeftLowerLeg, B::kRightLowerLeg, {"leg", "lowerleg", "calf", "shin", "knee", "lowerleg1"}},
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

namespace {

// Joints by their names alone: the aliases, then fingers by name under each
// named hand (the first three joints of each; metacarpals and tips left out).
std::array<int, kHumanoidBoneCount> joints_by_name(const CharacterSkeleton& s, const std::vector<NameKey>& keys) {
  std::array<int, kHumanoidBoneCount> out;
  out.fill(-1);
  for (const Alias& a : aliases())
    for (const char* k : a.keys)
      for (int i = 0; i < s.joint_count(); ++i) {
        const NameKey& nk = keys[size_t(i)];
        const bool sided = a.left != a.right;
        if (nk.key != k || sided == (nk.side == Side::kNone)) continue;
        const B bone = !sided || nk.side == Side::kLeft ? a.left : a.right;
        if (out[size_t(bone)] < 0) out[size_t(bone)] = i;
      }
  const std::vector<std::vector<const char*>> finger_words = {
      {"thumb", "finger1"}, {"index", "finger2"}, {"middle", "mid", "finger3"}, {"ring", "finger4"}, {"pinky", "little", "finger5"}};
  for (bool left : {true, false}) {
    const int hand = out[size_t(left ? B::kLeftHand : B::kRightHand)];
    if (hand < 0) continue;
    const std::vector<HumanoidBone> bones = finger_bones(left);
    for (size_t f = 0; f < 5; ++f) {
      std::vector<int> chain;
      for (int i = 0; i < s.joint_count(); ++i) {
        const std::string& k = keys[size_t(i)].key;
        if (!is_ancestor(s, hand, i)) continue;
        bool named = false;
        for (const char* w : finger_words[f]) named = named || k.find(w) != std::string::npos;
        // Metacarpals of the four fingers (UE5) have no humanoid bone; the
        // thumb's metacarpal is its first joint (VRM thumbMetacarpal).
        if (!named || (f > 0 && k.find("metacarpal") != std::string::npos)) continue;
        bool end = false;
        for (const char* w : {"leaf", "end", "tip", "nub", "null"}) end = end || k.find(w) != std::string::npos;
        if (!end) chain.push_back(i);
      }
      std::stable_sort(chain.begin(), chain.end(), [&](int a, int b) { return depth(s, a) < depth(s, b); });
      for (size_t k = 0; k < chain.size() && k < 3; ++k) out[size_t(bones[3 * f + k])] = chain[k];
    }
  }
  return out;
}

// Names only: the spine is the joints between the hips and the neck (or the
// shoulders' common parent): spine, chest, ..., upperChest.
void spine_by_hierarchy(const CharacterSkeleton& s, std::array<int, kHumanoidBoneCount>& j) {
  const int hips = j[size_t(B::kHips)], neck = j[size_t(B::kNeck)];
  int top = neck;
  if (top < 0 && j[size_t(B::kLeftShoulder)] >= 0) top = s.joints[size_t(j[size_t(B::kLeftShoulder)])].parent;
  if (hips < 0 || top < 0 || !is_ancestor(s, hips, top)) return;
  std::vector<int> chain;
  for (int k = top == neck ? s.joints[size_t(top)].parent : top; k >= 0 && k != hips; k = s.joints[size_t(k)].parent)
    chain.insert(chain.begin(), k);
  if (!chain.empty()) j[size_t(B::kSpine)] = chain.front();
  if (chain.size() >= 2) j[size_t(B::kChest)] = chain[1];
  if (chain.size() >= 3) j[size_t(B::kUpperChest)] = chain.back();
}

const char* part_name(RigPart p) {
  switch (p) {
    case RigPart::kTorso: return "torso";
    case RigPart::kHead: return "head";
    case RigPart::kLeftArm: return "left arm";
    case RigPart::kRightArm: return "right arm";
    case RigPart::kLeftHand: return "left hand";
    case RigPart::kRightHand: return "right hand";
    case RigPart::kLeftLeg: return "left leg";
    case RigPart::kRightLeg: return "right leg";
  }
  return "?";
}

bool left_part(RigPart p) { return p == RigPart::kLeftArm || p == RigPart::kLeftHand || p == RigPart::kLeftLeg; }
bool right_part(RigPart p) { return p == RigPart::kRightArm || p == RigPart::kRightHand || p == RigPart::kRightLeg; }

// Names set against the structure, bone by bone.
struct Merged {
  std::array<int, kHumanoidBoneCount> joint;
  std::array<DetectionBasis, kHumanoidBoneCount> basis;
  std::array<std::string, kHumanoidBoneCount> why;
  int name_over_structure = 0, wrong_part = 0;
};

Merged merge(const CharacterSkeleton& s, const std::array<int, kHumanoidBoneCount>& by_name, const RigStructure& rig,
             MapDetection& det) {
  Merged m;
  m.joint.fill(-1);
  m.basis.fill(DetectionBasis::kStructure);
  auto quoted = [&](int j) { return "'" + s.joints[size_t(j)].name + "'"; };
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const auto bone = static_cast<B>(b);
    const std::string bn = humanoid_bone_name(bone);
    int nb = by_name[size_t(b)];
    const int sb = rig.joint[size_t(b)];
    if (nb >= 0 && !bone_fits_part(bone, rig.part[size_t(nb)])) {
      det.conflicts.push_back(bn + ": " + quoted(nb) + " reads as " + bn + " by its name but lies in the " +
                              part_name(rig.part[size_t(nb)]) + (sb >= 0 ? "; " + quoted(sb) + " by structure is kept" : "; left out"));
      ++m.wrong_part;
      nb = -1;
    }
    if (nb >= 0) {
      m.joint[size_t(b)] = nb;
      m.basis[size_t(b)] = nb == sb ? DetectionBasis::kBoth : DetectionBasis::kName;
      m.why[size_t(b)] = nb == sb ? "its name, and " + rig.why[size_t(b)] : "its name";
      if (sb >= 0 && sb != nb) {
        det.conflicts.push_back(bn + ": the name says " + quoted(nb) + ", the structure " + quoted(sb) + " (" + rig.why[size_t(b)] +
                                "); the name is kept, in the same part of the body");
        ++m.name_over_structure;
      }
    } else if (sb >= 0) {
      m.joint[size_t(b)] = sb;
      m.why[size_t(b)] = rig.why[size_t(b)];
    }
  }
  // Chains in order down the body; where names break one, the structure's is kept.
  auto revert = [&](const std::vector<B>& chain, const std::string& what) {
    det.conflicts.push_back("the names put the " + what + " joints out of order; the structure's " + what + " chain is kept");
    for (B b : chain) {
      const int sb = rig.joint[size_t(b)];
      m.joint[size_t(b)] = sb;
      m.basis[size_t(b)] = sb >= 0 && sb == by_name[size_t(b)] ? DetectionBasis::kBoth : DetectionBasis::kStructure;
      m.why[size_t(b)] = rig.why[size_t(b)];
    }
  };
  auto in_order = [&](const std::vector<B>& chain, bool last_may_repeat) {
    int above = -1;
    for (size_t k = 0; k < chain.size(); ++k) {
      const int j = m.joint[size_t(chain[k])];
      if (j < 0) continue;
      const bool repeat = last_may_repeat && k + 1 == chain.size() && j == above;
      if (above >= 0 && !repeat && !is_ancestor(s, above, j)) return false;
      above = j;
    }
    return true;
  };
  const std::vector<B> trunk = {B::kHips, B::kSpine, B::kChest, B::kUpperChest, B::kNeck, B::kHead};
  if (!in_order(trunk, false)) revert(trunk, "spine and neck");
  for (bool left : {true, false}) {
    auto side = [&](B l) { return left ? l : mirrored_bone(l); };
    const std::vector<B> arm = {side(B::kLeftShoulder), side(B::kLeftUpperArm), side(B::kLeftLowerArm), side(B::kLeftHand)};
    const std::vector<B> leg = {side(B::kLeftUpperLeg), side(B::kLeftLowerLeg), side(B::kLeftFoot), side(B::kLeftToes)};
    if (!in_order(arm, rig.hand_folded[left ? 0 : 1])) revert(arm, left ? "left arm" : "right arm");
    if (!in_order(leg, false)) revert(leg, left ? "left leg" : "right leg");
  }
  // One joint, one bone (but a folded hand, which shares the forearm's joint).
  std::vector<int> owner(size_t(s.joint_count()), -1);
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const int j = m.joint[size_t(b)];
    if (j < 0) continue;
    const int first = owner[size_t(j)];
    if (first < 0) {
      owner[size_t(j)] = b;
      continue;
    }
    const auto bone = static_cast<B>(b);
    const bool folded = (bone == B::kLeftHand && first == int(B::kLeftLowerArm) && rig.hand_folded[0]) ||
                        (bone == B::kRightHand && first == int(B::kRightLowerArm) && rig.hand_folded[1]);
    if (folded) continue;
    const int drop = m.basis[size_t(b)] == DetectionBasis::kStructure ? b : first;
    const int keep = drop == b ? first : b;
    det.conflicts.push_back(std::string(humanoid_bone_name(static_cast<B>(drop))) + ": " + quoted(j) + " is already " +
                            humanoid_bone_name(static_cast<B>(keep)) + "; left out");
    m.joint[size_t(drop)] = -1;
    owner[size_t(j)] = keep;
  }
  return m;
}

}  // namespace

const char* detection_basis_name(DetectionBasis basis) {
  switch (basis) {
    case DetectionBasis::kName: return "name";
    case DetectionBasis::kStructure: return "structure";
    case DetectionBasis::kBoth: return "both";
  }
  return "?";
}

int MapDetection::count(DetectionBasis basis) const {
  return int(std::count_if(bones.begin(), bones.end(), [&](const DetectedBone& b) { return b.basis == basis; }));
}

std::string MapDetection::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "detected by %s, confidence %.2f: %zu bones, %d by name and structure, %d by structure, %d by name; %zu conflicts",
                method.c_str(), confidence, bones.size(), count(DetectionBasis::kBoth), count(DetectionBasis::kStructure),
                count(DetectionBasis::kName), conflicts.size());
  return buf;
}

std::string MapDetection::text() const {
  std::string out = summary() + "\n";
  for (const DetectedBone& b : bones)
    out += std::string("  ") + humanoid_bone_name(b.bone) + " = " + b.joint + " (" + detection_basis_name(b.basis) + ": " + b.why + ")\n";
  for (const std::string& c : conflicts) out += "conflict: " + c + "\n";
  for (const std::string& n : notes) out += "note: " + n + "\n";
  return out;
}

nlohmann::ordered_json MapDetection::to_json() const {
  nlohmann::ordered_json bones_json = nlohmann::ordered_json::array();
  for (const DetectedBone& b : bones)
    bones_json.push_back({{"bone", humanoid_bone_name(b.bone)},
                          {"joint", b.joint},
                          {"joint_index", b.joint_index},
                          {"by", detection_basis_name(b.basis)},
                          {"why", b.why}});
  return {{"format", kFormat},
          {"format_version", 1},
          {"confidence", confidence},
          {"method", method},
          {"joint_names_read", names_read},
          {"joint_count", joint_count},
          {"counts",
           {{"both", count(DetectionBasis::kBoth)}, {"structure", count(DetectionBasis::kStructure)}, {"name", count(DetectionBasis::kName)}}},
          {"bones", bones_json},
          {"conflicts", conflicts},
          {"notes", notes}};
}

RetargetMap detect_retarget_map(const CharacterSkeleton& s) {
  RetargetMap map;
  map.name = "auto";
  map.convention = "auto";
  const int n = s.joint_count();
  std::vector<NameKey> keys;
  std::vector<char> helper;
  for (const CharacterJoint& j : s.joints) {
    keys.push_back(name_key(j.name));
    helper.push_back(helper_key(keys.back().key) ? 1 : 0);
  }
  const std::array<int, kHumanoidBoneCount> by_name = joints_by_name(s, keys);
  RigStructure rig = find_rig_structure(s, helper);
  auto det = std::make_shared<MapDetection>();
  det->joint_count = n;
  det->names_read = std::any_of(by_name.begin(), by_name.end(), [](int j) { return j >= 0; });
  Merged m;
  double side_penalty = 0.0;
  if (rig.found) {
    // Left and right: the names' against the rest pose's.
    int agree = 0, disagree = 0;
    for (int j = 0; j < n; ++j) {
      const Side side = keys[size_t(j)].side;
      const RigPart p = rig.part[size_t(j)];
      if (side == Side::kNone || !(left_part(p) || right_part(p))) continue;
      ((side == Side::kLeft) == left_part(p) ? agree : disagree)++;
    }
    if (disagree > agree) {
      rig.swap_sides();
      if (rig.sides_from_default_facing) {
        det->notes.push_back("left and right from the joint names (the rest pose does not show which way the character faces)");
      } else {
        det->conflicts.push_back("the joint names' left and right are the mirror of the rest pose's; the names' sides are kept");
        side_penalty = 0.1;
      }
    }
    m = merge(s, by_name, rig, *det);
  } else {
    m.joint = by_name;
    spine_by_hierarchy(s, m.joint);
    m.basis.fill(DetectionBasis::kName);
    for (int b = 0; b < kHumanoidBoneCount; ++b)
      m.why[size_t(b)] = by_name[size_t(b)] >= 0 ? "its name" : "between the named hips and neck";
    det->notes.push_back("no humanoid structure found (" + rig.failure + "): joints from their names alone");
  }
  int mapped = 0, named = 0;
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const int j = m.joint[size_t(b)];
    if (j < 0) continue;
    const auto bone = static_cast<B>(b);
    map.bones[bone] = s.joints[size_t(j)].name;
    det->bones.push_back({bone, s.joints[size_t(j)].name, j, m.basis[size_t(b)], m.why[size_t(b)]});
    ++mapped;
    if (m.basis[size_t(b)] != DetectionBasis::kStructure) ++named;
  }
  if (rig.found) {
    if (!det->names_read) {
      det->method = "structure alone";
      det->confidence = 0.75 * rig.quality;
      det->notes.push_back("no joint name reads as a humanoid bone: the map comes from the skeleton's structure alone");
    } else {
      det->method = "names and structure";
      const int both = det->count(DetectionBasis::kBoth);
      const double agreement = double(both) / std::max(1, both + m.name_over_structure + m.wrong_part);
      const double coverage = double(named) / std::max(1, mapped);
      det->confidence = rig.quality * (0.75 + 0.25 * agreement * coverage) - side_penalty;
    }
    for (const std::string& note : rig.notes) det->notes.push_back(note);
  } else {
    det->method = "names alone";
    int core = 0;
    for (B b : {B::kHips, B::kLeftUpperArm, B::kLeftLowerArm, B::kLeftHand, B::kRightUpperArm, B::kRightLowerArm, B::kRightHand})
      core += m.joint[size_t(b)] >= 0;
    det->confidence = 0.6 * core / 7.0;
  }
  det->confidence = std::clamp(det->confidence, 0.0, 1.0);
  map.description = "detected by " + det->method;
  map.ignore = {B::kLeftEye, B::kRightEye, B::kJaw};
  map.detection = det;
  return map;
}

bool BoundRetargetMap::hand_folded(bool left) const {
  const int hand = (*this)[left ? B::kLeftHand : B::kRightHand];
  return hand >= 0 && hand == (*this)[left ? B::kLeftLowerArm : B::kRightLowerArm];
}

int BoundRetargetMap::folded_forearm_end(bool left) const {
  if (!hand_folded(left)) return -1;
  const std::vector<HumanoidBone> f = finger_bones(left);
  for (size_t k : {6, 3, 9, 12, 0})  // middle, index, ring, little proximal, thumb metacarpal
    if ((*this)[f[k]] >= 0) return (*this)[f[k]];
  return -1;
}

nlohmann::ordered_json retarget_report_json(const BoundRetargetMap& map, const std::string& character) {
  const RetargetReport& r = map.report;
  nlohmann::ordered_json matched = nlohmann::ordered_json::array();
  for (const auto& [bone, joint] : r.matched) matched.push_back({{"bone", bone}, {"joint", joint}});
  auto axis = [&](int column) {
    const glm::dvec3 v = map.character_frame[column];
    return nlohmann::ordered_json::array({v.x, v.y, v.z});
  };
  return {{"format", RetargetReport::kFormat},
          {"format_version", 1},
          {"character", character},
          {"map", r.map_name},
          {"map_from", r.map_from},
          {"detection", r.detection ? r.detection->to_json() : nlohmann::ordered_json(nullptr)},
          {"matched", matched},
          {"missing_bones", r.missing_bones},
          {"unused_joints", r.unused_joints.size()},
          {"up", axis(1)},
          {"forward", axis(2)},
          {"metres_per_unit", map.metres_per_unit},
          {"notes", r.notes}};
}

BoundRetargetMap bind_retarget_map(const RetargetMap& map, const CharacterSkeleton& s,
                                   const nlohmann::ordered_json* gltf_json, const std::string& label) {
  BoundRetargetMap out;
  out.joint.fill(-1);
  out.ignored.fill(false);
  out.rest_correction_deg.fill(glm::dvec3(0.0));
  RetargetReport& report = out.report;
  report.map_name = map.name;
  report.map_from = map.detection ? "detected" : map.source.empty() ? "preset" : "file";
  report.detection = map.detection;
  // A map detected on this very skeleton finds its joints by index (names may repeat or be empty).
  const bool same_skeleton = map.detection && map.detection->joint_count == s.joint_count() &&
                             std::all_of(map.detection->bones.begin(), map.detection->bones.end(), [&](const DetectedBone& b) {
                               return b.joint_index >= 0 && b.joint_index < s.joint_count() &&
                                      s.joints[size_t(b.joint_index)].name == b.joint;
                             });
  if (same_skeleton) {
    for (const DetectedBone& b : map.detection->bones) out.joint[size_t(b.bone)] = b.joint_index;
  } else if (!map.bones_from_extension.empty()) {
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
  if (map.detection) {
    report.notes.push_back(map.detection->summary());
    for (const std::string& c : map.detection->conflicts) report.notes.push_back("detection conflict: " + c);
    for (const std::string& n : map.detection->notes) report.notes.push_back("detection: " + n);
  }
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
