// Detection of the humanoid in skeletons of the common rig families, each
// made here from the mannequin's proportions with that family's names,
// helper joints (twist, carpal, metacarpal, IK), units and axes, and
// arbitrary local rest rotations as exporters leave them; then skeletons
// with no usable names and a robot without hand joints. Every detected map
// must retarget a generated take with each mapped bone within 3° of the
// generated direction.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <glm/geometric.hpp>
#include <map>

#include "core/error.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "retarget/map_detection.h"
#include "schema_validation.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

// A skeleton described by world positions, joint by joint, edited as the
// rig families differ, then built with pseudo-random local rest rotations.
class Rig {
 public:
  // The mannequin's joints (VRM 1.0 names) at their rest positions.
  static Rig mannequin() {
    Rig r;
    const CharacterSkeleton s = default_character(false).skeleton;
    std::vector<glm::dquat> rot;
    std::vector<glm::dvec3> pos;
    s.rest_pose(rot, pos);
    for (int j = 0; j < s.joint_count(); ++j)
      r.joints_.push_back({s.joints[size_t(j)].name, s.joints[size_t(j)].parent < 0 ? "" : s.joints[size_t(s.joints[size_t(j)].parent)].name,
                           pos[size_t(j)]});
    return r;
  }
  bool has(const std::string& name) const { return find(name) >= 0; }
  glm::dvec3 at(const std::string& name) const { return joints_[size_t(index(name))].at; }
  // A new joint on the segment from `child`'s parent to `child`, `t` of the way.
  void between(const std::string& child, const std::string& name, double t) {
    Joint& c = joints_[size_t(index(child))];
    const glm::dvec3 p = at(c.parent);
    joints_.push_back({name, c.parent, p + t * (c.at - p)});
    joints_[size_t(index(child))].parent = name;
  }
  void leaf(const std::string& parent, const std::string& name, const glm::dvec3& at) { joints_.push_back({name, parent, at}); }
  // A new joint under `parent` that carries `children`.
  void carrier(const std::string& parent, const std::string& name, const glm::dvec3& at, const std::vector<std::string>& children) {
    joints_.push_back({name, parent, at});
    for (const std::string& c : children) joints_[size_t(index(c))].parent = name;
  }
  // A new root at `at` above the current root.
  void root(const std::string& name, const glm::dvec3& at) {
    for (Joint& j : joints_)
      if (j.parent.empty()) j.parent = name;
    joints_.push_back({name, "", at});
  }
  // The joint goes; its children hang from its parent.
  void remove(const std::string& name) {
    const std::string parent = joints_[size_t(index(name))].parent;
    for (Joint& j : joints_)
      if (j.parent == name) j.parent = parent;
    joints_.erase(joints_.begin() + std::ptrdiff_t(index(name)));
  }
  void remove_subtree(const std::string& name) {
    for (size_t i = 0; i < joints_.size();)
      if (joints_[i].parent == name) remove_subtree(joints_[i].name), i = 0;
      else ++i;
    remove(name);
  }
  void rename(const std::function<std::string(const std::string&)>& f) {
    for (Joint& j : joints_) {
      j.name = f(j.name);
      if (!j.parent.empty()) j.parent = f(j.parent);
    }
  }
  // Parents first; positions scaled and turned into the scene's axes; every
  // joint given a rest rotation of its own (positions kept).
  CharacterSkeleton build(double scale = 1.0, const glm::dquat& turn = glm::dquat(1, 0, 0, 0)) const {
    CharacterSkeleton s;
    std::vector<int> order;
    std::function<void(const std::string&)> visit = [&](const std::string& parent) {
      for (size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].parent == parent) {
          order.push_back(int(i));
          visit(joints_[i].name);
        }
    };
    visit("");
    std::map<std::string, int> built;
    std::vector<glm::dquat> world_rot;
    std::vector<glm::dvec3> world_pos;
    for (int i : order) {
      const Joint& src = joints_[size_t(i)];
      const size_t k = s.joints.size();
      const glm::dquat local = glm::normalize(glm::dquat(1.0, 0.3 * std::sin(1.7 * double(k)), 0.4 * std::cos(2.3 * double(k)),
                                                         0.25 * std::sin(0.9 * double(k) + 1.0)));
      const glm::dvec3 world = turn * (scale * src.at);
      CharacterJoint j;
      j.name = src.name;
      j.rotation = local;
      if (src.parent.empty()) {
        j.translation = world;
        world_rot.push_back(local);
      } else {
        const int p = built.at(src.parent);
        j.parent = p;
        j.translation = glm::inverse(world_rot[size_t(p)]) * (world - world_pos[size_t(p)]);
        world_rot.push_back(world_rot[size_t(p)] * local);
      }
      world_pos.push_back(world);
      built[src.name] = int(k);
      s.joints.push_back(j);
    }
    s.validate("test rig");
    return s;
  }

 private:
  struct Joint {
    std::string name, parent;
    glm::dvec3 at;
  };
  std::vector<Joint> joints_;
  int find(const std::string& name) const {
    for (size_t i = 0; i < joints_.size(); ++i)
      if (joints_[i].name == name) return int(i);
    return -1;
  }
  int index(const std::string& name) const {
    const int i = find(name);
    if (i < 0) throw std::runtime_error("test rig has no joint " + name);
    return i;
  }
};

// The VRM name split into side ("l", "r" or "") and the rest ("UpperArm").
std::pair<std::string, std::string> split(const std::string& vrm) {
  if (vrm.rfind("left", 0) == 0) return {"l", vrm.substr(4)};
  if (vrm.rfind("right", 0) == 0) return {"r", vrm.substr(5)};
  return {"", vrm};
}

const char* const kFingers[5] = {"Thumb", "Index", "Middle", "Ring", "Little"};

// The mannequin's name of finger `f` (0 thumb .. 4 little), joint `k` (0 first .. 3 tip).
std::string finger_vrm(const std::string& side, int f, int k) {
  static const char* thumb[4] = {"Metacarpal", "Proximal", "Distal", "Tip"};
  static const char* other[4] = {"Proximal", "Intermediate", "Distal", "Tip"};
  return side + kFingers[f] + (f == 0 ? thumb : other)[k];
}

// Finger `f` and joint `k` of a mannequin finger name without its side, or false.
bool finger_of(const std::string& rest, int& f, int& k) {
  for (f = 0; f < 5; ++f)
    for (k = 0; k < 4; ++k)
      if (rest == finger_vrm("", f, k)) return true;
  return false;
}

// A rig family: how its names are made from the mannequin's, and its own joints.
struct Family {
  const char* name;
  std::function<std::string(const std::string&)> rename;  // VRM name (and the mannequin's end joints) → family name
  std::function<void(Rig&)> edit;                          // helper joints, after renaming
  double scale = 1.0;
  glm::dquat turn{1, 0, 0, 0};
};

// Names for the sided joints by the rest of the VRM name; centre joints by theirs.
using Table = std::map<std::string, std::string>;
std::function<std::string(const std::string&)> table_names(const Table& centre, const Table& sided,
                                                           const std::function<std::string(const std::string&, const std::string&)>& fmt,
                                                           const std::function<std::string(int, int)>& finger) {
  return [=](const std::string& vrm) {
    const auto [side, rest] = split(vrm);
    if (side.empty()) return centre.count(rest) ? centre.at(rest) : vrm;
    int f = 0, k = 0;
    if (finger_of(rest, f, k)) return fmt(side, finger(f, k));
    return sided.count(rest) ? fmt(side, sided.at(rest)) : vrm;
  };
}

const glm::dquat kZUpFacingMinusY = glm::angleAxis(M_PI / 2, glm::dvec3(1, 0, 0));  // Blender's axes
const glm::dquat kFacingMinusZ = glm::angleAxis(M_PI, glm::dvec3(0, 1, 0));       // VRM 0.x

std::string upper_first(std::string s) {
  s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::vector<Family> families() {
  std::vector<Family> out;
  // GENEA / Talking With Hands.
  out.push_back({"genea_b",
                 table_names({{"hips", "b_root"}, {"spine", "b_spine0"}, {"chest", "b_spine1"}, {"upperChest", "b_spine3"},
                              {"neck", "b_neck0"}, {"head", "b_head"}, {"headEnd", "b_head_null"}},
                             {{"Shoulder", "shoulder"}, {"UpperArm", "arm"}, {"LowerArm", "forearm"}, {"Hand", "wrist"},
                              {"UpperLeg", "upleg"}, {"LowerLeg", "leg"}, {"Foot", "foot"}, {"Toes", "toe"}, {"ToesEnd", "toe_null"}},
                             [](const std::string& side, const std::string& base) { return "b_" + side + "_" + base; },
                             [](int f, int k) {
                               static const char* n[5] = {"thumb", "index", "middle", "ring", "pinky"};
                               if (k == 3) return std::string(n[f]) + "_null";
                               return std::string(n[f]) + std::to_string(f == 0 ? k : k + 1);
                             }),
                 [](Rig& r) {
                   r.between("b_spine3", "b_spine2", 0.5);
                   r.root("body_world", {0, 0, 0});
                   for (const char* s : {"l", "r"}) {
                     const std::string p = std::string("b_") + s + "_";
                     r.between(p + "forearm", p + "arm_twist", 0.5);
                     r.between(p + "wrist", p + "wrist_twist", 0.5);
                     r.between(p + "foot", p + "foot_twist", 0.5);
                   }
                 }});
  // Rigify deform bones, z up facing -y.
  auto rigify = [](const std::string& prefix, const char* l, const char* r) {
    const std::string p = prefix;
    return table_names({{"hips", p + "spine"}, {"spine", p + "spine.001"}, {"chest", p + "spine.002"}, {"upperChest", p + "spine.003"},
                        {"neck", p + "spine.004"}, {"head", p + "spine.006"}, {"headEnd", p + "head_end"}},
                       {{"Shoulder", "shoulder"}, {"UpperArm", "upper_arm"}, {"LowerArm", "forearm"}, {"Hand", "hand"},
                        {"UpperLeg", "thigh"}, {"LowerLeg", "shin"}, {"Foot", "foot"}, {"Toes", "toe"}, {"ToesEnd", "toe_end"}},
                       [=](const std::string& side, const std::string& base) { return p + base + (side == "l" ? l : r); },
                       [](int f, int k) {
                         static const char* n[5] = {"thumb", "f_index", "f_middle", "f_ring", "f_pinky"};
                         return std::string(n[f]) + ".0" + std::to_string(k + 1);
                       });
  };
  auto rigify_edit = [](const std::string& prefix, const std::string& l, const std::string& r) {
    return [=](Rig& rig) {
      auto n = [&](const std::string& base) { return prefix + base; };
      rig.between(n("spine.006"), n("spine.005"), 0.5);
      rig.remove(n("head_end"));
      for (const std::string& side : {l, r}) {
        auto sn = [&](const std::string& base) { return prefix + base + side; };
        rig.between(sn("forearm"), sn("upper_arm") + ".001", 0.5);
        rig.between(sn("hand"), sn("forearm") + ".001", 0.5);
        rig.between(sn("shin"), sn("thigh") + ".001", 0.5);
        rig.between(sn("foot"), sn("shin") + ".001", 0.5);
        for (int f = 0; f < 5; ++f) rig.remove(sn(std::string(f == 0 ? "thumb" : f == 1 ? "f_index" : f == 2 ? "f_middle" : f == 3 ? "f_ring" : "f_pinky") + ".04"));
        rig.remove(sn("toe_end"));
        // Palm bones between the hand and the fingers; the thumb hangs from the first.
        const glm::dvec3 hand = rig.at(sn("hand"));
        const char* fingers[4] = {"f_index", "f_middle", "f_ring", "f_pinky"};
        for (int p = 0; p < 4; ++p) {
          const std::string first = sn(std::string(fingers[p]) + ".01");
          std::vector<std::string> carried = {first};
          if (p == 0) carried.push_back(sn("thumb.01"));
          rig.carrier(sn("hand"), prefix + "palm.0" + std::to_string(p + 1) + side, hand + 0.15 * (rig.at(first) - hand), carried);
        }
      }
    };
  };
  out.push_back({"rigify_def", rigify("DEF-", ".L", ".R"), rigify_edit("DEF-", ".L", ".R"), 1.0, kZUpFacingMinusY});
  out.push_back({"rigify_org_lowercase", rigify("ORG-", ".l", ".r"), rigify_edit("ORG-", ".l", ".r"), 1.0, kZUpFacingMinusY});
  // Blender's human metarig: the same names without prefixes, and pelvis / breast / heel bones.
  out.push_back({"blender_metarig", rigify("", ".L", ".R"),
                 [edit = rigify_edit("", ".L", ".R")](Rig& r) {
                   edit(r);
                   for (const char* s : {".L", ".R"}) {
                     const double x = s[1] == 'L' ? 1 : -1;
                     r.leaf("spine", std::string("pelvis") + s, r.at("spine") + glm::dvec3(0.08 * x, 0.02, 0.05));
                     r.leaf("spine.003", std::string("breast") + s, r.at("spine.003") + glm::dvec3(0.1 * x, -0.05, 0.1));
                     r.leaf(std::string("foot") + s, std::string("heel.02") + s, r.at(std::string("foot") + s) + glm::dvec3(0, -0.05, -0.04));
                   }
                 },
                 1.0, kZUpFacingMinusY});
  // Daz Genesis, centimetres: bend and twist joints, carpals, metatarsals, eyes and jaw.
  out.push_back({"daz_genesis",
                 table_names({{"hips", "hip"}, {"spine", "abdomenLower"}, {"chest", "abdomenUpper"}, {"upperChest", "chestUpper"},
                              {"neck", "neckLower"}, {"head", "head"}, {"headEnd", "head_end"}},
                             {{"Shoulder", "Collar"}, {"UpperArm", "ShldrBend"}, {"LowerArm", "ForearmBend"}, {"Hand", "Hand"},
                              {"UpperLeg", "ThighBend"}, {"LowerLeg", "Shin"}, {"Foot", "Foot"}, {"Toes", "Toe"}, {"ToesEnd", "Toe_end"}},
                             [](const std::string& side, const std::string& base) { return side + base; },
                             [](int f, int k) {
                               static const char* n[5] = {"Thumb", "Index", "Mid", "Ring", "Pinky"};
                               return std::string(n[f]) + std::to_string(k + 1);
                             }),
                 [](Rig& r) {
                   r.between("chestUpper", "chestLower", 0.5);
                   r.between("head", "neckUpper", 0.5);
                   r.remove("head_end");
                   const glm::dvec3 head = r.at("head");
                   r.leaf("head", "lEye", head + glm::dvec3(0.03, 0.07, 0.08));
                   r.leaf("head", "rEye", head + glm::dvec3(-0.03, 0.07, 0.08));
                   r.leaf("head", "lowerJaw", head + glm::dvec3(0, 0.0, 0.05));
                   r.carrier("hip", "pelvis", r.at("hip") + glm::dvec3(0, -0.02, 0), {"lThighBend", "rThighBend"});
                   for (const char* s : {"l", "r"}) {
                     const std::string p = s;
                     r.between(p + "ForearmBend", p + "ShldrTwist", 0.5);
                     r.between(p + "Hand", p + "ForearmTwist", 0.5);
                     r.between(p + "Shin", p + "ThighTwist", 0.5);
                     r.between(p + "Toe", p + "Metatarsals", 0.5);
                     r.remove(p + "Toe_end");
                     for (const char* f : {"Thumb4", "Index4", "Mid4", "Ring4", "Pinky4"}) r.remove(p + f);
                     const glm::dvec3 hand = r.at(p + "Hand");
                     r.carrier(p + "Hand", p + "Carpal1", hand + 0.2 * (r.at(p + "Index1") - hand), {p + "Index1", p + "Mid1"});
                     r.carrier(p + "Hand", p + "Carpal2", hand + 0.2 * (r.at(p + "Ring1") - hand), {p + "Ring1", p + "Pinky1"});
                     r.leaf("chestUpper", p + "Pectoral", r.at("chestUpper") + glm::dvec3(p == "l" ? 0.08 : -0.08, -0.05, 0.1));
                   }
                 },
                 100.0});
  // Character Creator / iClone, centimetres: a floor root, a pelvis carrying the legs, twist leaves.
  out.push_back({"character_creator",
                 table_names({{"hips", "CC_Base_Hip"}, {"spine", "CC_Base_Waist"}, {"chest", "CC_Base_Spine01"},
                              {"upperChest", "CC_Base_Spine02"}, {"neck", "CC_Base_NeckTwist01"}, {"head", "CC_Base_Head"},
                              {"headEnd", "CC_Base_Head_end"}},
                             {{"Shoulder", "Clavicle"}, {"UpperArm", "Upperarm"}, {"LowerArm", "Forearm"}, {"Hand", "Hand"},
                              {"UpperLeg", "Thigh"}, {"LowerLeg", "Calf"}, {"Foot", "Foot"}, {"Toes", "ToeBase"}, {"ToesEnd", "ToeBase_end"}},
                             [](const std::string& side, const std::string& base) { return "CC_Base_" + upper_first(side) + "_" + base; },
                             [](int f, int k) {
                               static const char* n[5] = {"Thumb", "Index", "Mid", "Ring", "Pinky"};
                               return std::string(n[f]) + std::to_string(k + 1);
                             }),
                 [](Rig& r) {
                   r.root("CC_Base_BoneRoot", {0, 0, 0});
                   r.between("CC_Base_Head", "CC_Base_NeckTwist02", 0.5);
                   r.remove("CC_Base_Head_end");
                   r.carrier("CC_Base_Hip", "CC_Base_Pelvis", r.at("CC_Base_Hip"), {"CC_Base_L_Thigh", "CC_Base_R_Thigh"});
                   for (const char* s : {"L", "R"}) {
                     const std::string p = std::string("CC_Base_") + s + "_";
                     for (const char* f : {"Thumb4", "Index4", "Mid4", "Ring4", "Pinky4"}) r.remove(p + f);
                     r.leaf(p + "Upperarm", p + "UpperarmTwist01", 0.5 * (r.at(p + "Upperarm") + r.at(p + "Forearm")));
                     r.leaf(p + "Forearm", p + "ForearmTwist01", 0.5 * (r.at(p + "Forearm") + r.at(p + "Hand")));
                     r.leaf(p + "Thigh", p + "ThighTwist01", 0.5 * (r.at(p + "Thigh") + r.at(p + "Calf")));
                   }
                 },
                 100.0});
  // MakeHuman's default skeleton: long spine and neck, split limbs, metacarpals.
  out.push_back({"makehuman",
                 table_names({{"hips", "root"}, {"spine", "spine05"}, {"chest", "spine04"}, {"upperChest", "spine01"},
                              {"neck", "neck01"}, {"head", "head"}, {"headEnd", "head_end"}},
                             {{"Shoulder", "clavicle"}, {"UpperArm", "upperarm01"}, {"LowerArm", "lowerarm01"}, {"Hand", "wrist"},
                              {"UpperLeg", "upperleg01"}, {"LowerLeg", "lowerleg01"}, {"Foot", "foot"}, {"Toes", "toe1-1"},
                              {"ToesEnd", "toe1-2"}},
                             [](const std::string& side, const std::string& base) { return base + (side == "l" ? ".L" : ".R"); },
                             [](int f, int k) { return "finger" + std::to_string(f + 1) + "-" + std::to_string(k + 1); }),
                 [](Rig& r) {
                   r.between("spine01", "spine03", 0.33);
                   r.between("spine01", "spine02", 0.5);
                   r.between("head", "neck02", 0.33);
                   r.between("head", "neck03", 0.5);
                   r.remove("head_end");
                   for (const char* s : {".L", ".R"}) {
                     auto n = [&](const std::string& base) { return base + s; };
                     r.between(n("upperarm01"), n("shoulder01"), 0.5);
                     r.between(n("lowerarm01"), n("upperarm02"), 0.5);
                     r.between(n("wrist"), n("lowerarm02"), 0.5);
                     r.between(n("upperleg01"), n("pelvis"), 0.3);
                     r.between(n("lowerleg01"), n("upperleg02"), 0.5);
                     r.between(n("foot"), n("lowerleg02"), 0.5);
                     for (int f = 1; f <= 5; ++f) r.remove(n("finger" + std::to_string(f) + "-4"));
                     for (int f = 2; f <= 5; ++f)
                       r.carrier(n("wrist"), n("metacarpal" + std::to_string(f - 1)), r.at(n("wrist")) + glm::dvec3(0, 0, 0.005 * (3 - f)),
                                 {n("finger" + std::to_string(f) + "-1")});
                   }
                 }});
  // VRoid / VRM 0.x: J_Bip_ names, facing -z, secondary (bust, hair) chains.
  out.push_back({"vroid",
                 [](const std::string& vrm) {
                   const auto [side, rest] = split(vrm);
                   int f = 0, k = 0;
                   std::string base = rest;
                   if (finger_of(rest, f, k)) base = std::string(kFingers[f]) + std::to_string(k + 1);
                   if (rest == "Toes") base = "ToeBase";
                   return side.empty() ? "J_Bip_C_" + upper_first(rest) : "J_Bip_" + std::string(side == "l" ? "L_" : "R_") + base;
                 },
                 [](Rig& r) {
                   for (const char* s : {"L", "R"}) {
                     const std::string side = s;
                     const double x = side == "L" ? 1 : -1;
                     const glm::dvec3 chest = r.at("J_Bip_C_UpperChest");
                     r.leaf("J_Bip_C_UpperChest", "J_Sec_" + side + "_Bust1", chest + glm::dvec3(0.09 * x, -0.05, 0.08));
                     r.leaf("J_Sec_" + side + "_Bust1", "J_Sec_" + side + "_Bust2", chest + glm::dvec3(0.09 * x, -0.05, 0.12));
                   }
                   const glm::dvec3 head = r.at("J_Bip_C_Head");
                   r.leaf("J_Bip_C_Head", "J_Sec_Hair1_01", head + glm::dvec3(0, 0.15, -0.08));
                   r.leaf("J_Sec_Hair1_01", "J_Sec_Hair2_01", head + glm::dvec3(0, 0.05, -0.14));
                   r.leaf("J_Sec_Hair2_01", "J_Sec_Hair3_01", head + glm::dvec3(0, -0.08, -0.15));
                 },
                 1.0, kFacingMinusZ});
  // Mixamo, with and without the mixamorig: prefix, centimetres.
  for (const char* prefix : {"mixamorig:", ""}) {
    out.push_back({*prefix ? "mixamo_prefixed" : "mixamo_bare",
                   [prefix = std::string(prefix)](const std::string& vrm) {
                     const auto [side, rest] = split(vrm);
                     static const std::map<std::string, std::string> m = {
                         {"Shoulder", "Shoulder"}, {"UpperArm", "Arm"}, {"LowerArm", "ForeArm"}, {"Hand", "Hand"}, {"UpperLeg", "UpLeg"},
                         {"LowerLeg", "Leg"}, {"Foot", "Foot"}, {"Toes", "ToeBase"}, {"ToesEnd", "Toe_End"}};
                     static const std::map<std::string, std::string> c = {{"hips", "Hips"}, {"spine", "Spine"}, {"chest", "Spine1"},
                                                                          {"upperChest", "Spine2"}, {"neck", "Neck"}, {"head", "Head"},
                                                                          {"headEnd", "HeadTop_End"}};
                     if (side.empty()) return c.count(rest) ? prefix + c.at(rest) : vrm;
                     const std::string s = side == "l" ? "Left" : "Right";
                     int f = 0, k = 0;
                     static const char* n[5] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
                     if (finger_of(rest, f, k)) return prefix + s + "Hand" + n[f] + std::to_string(k + 1);
                     return m.count(rest) ? prefix + s + m.at(rest) : vrm;
                   },
                   [](Rig&) {}, 100.0});
  }
  // CMU / BVH style: LowerBack, Neck1, the CMU hand (a finger base block and a thumb stub).
  out.push_back({"cmu_bvh",
                 [](const std::string& vrm) {
                   const auto [side, rest] = split(vrm);
                   static const std::map<std::string, std::string> c = {{"hips", "Hips"}, {"spine", "LowerBack"}, {"chest", "Spine"},
                                                                        {"upperChest", "Spine1"}, {"neck", "Neck"}, {"head", "Head"},
                                                                        {"headEnd", "HeadEnd"}};
                   static const std::map<std::string, std::string> m = {
                       {"Shoulder", "Shoulder"}, {"UpperArm", "Arm"}, {"LowerArm", "ForeArm"}, {"Hand", "Hand"}, {"UpperLeg", "UpLeg"},
                       {"LowerLeg", "Leg"}, {"Foot", "Foot"}, {"Toes", "ToeBase"}, {"ToesEnd", "ToeEnd"},
                       {"ThumbMetacarpal", "Thumb"}, {"MiddleProximal", "FingerBase"}, {"MiddleIntermediate", "HandIndex1"}};
                   if (side.empty()) return c.count(rest) ? c.at(rest) : vrm;
                   const std::string s = side == "l" ? "Left" : "Right";
                   if (rest == "ThumbMetacarpal") return std::string(side == "l" ? "L" : "R") + "Thumb";
                   return m.count(rest) ? s + m.at(rest) : vrm;
                 },
                 [](Rig& r) {
                   r.between("Head", "Neck1", 0.5);
                   // What the renaming left with mannequin names goes.
                   for (const char* s : {"left", "right"})
                     for (int f = 0; f < 5; ++f)
                       for (int k = 0; k < 4; ++k)
                         if (r.has(finger_vrm(s, f, k))) r.remove(finger_vrm(s, f, k));
                 }});
  // The Unreal mannequin: a floor root, twist leaves, IK bones at the hands and feet, UE5 metacarpals.
  out.push_back({"unreal_mannequin",
                 table_names({{"hips", "pelvis"}, {"spine", "spine_01"}, {"chest", "spine_02"}, {"upperChest", "spine_03"},
                              {"neck", "neck_01"}, {"head", "head"}, {"headEnd", "head_end"}},
                             {{"Shoulder", "clavicle"}, {"UpperArm", "upperarm"}, {"LowerArm", "lowerarm"}, {"Hand", "hand"},
                              {"UpperLeg", "thigh"}, {"LowerLeg", "calf"}, {"Foot", "foot"}, {"Toes", "ball"}, {"ToesEnd", "ball_end"}},
                             [](const std::string& side, const std::string& base) { return base + "_" + side; },
                             [](int f, int k) {
                               static const char* n[5] = {"thumb", "index", "middle", "ring", "pinky"};
                               return std::string(n[f]) + "_0" + std::to_string(k + 1);
                             }),
                 [](Rig& r) {
                   r.remove("head_end");
                   r.root("root", {0, 0, 0});
                   r.leaf("root", "ik_foot_root", {0, 0, 0});
                   r.leaf("root", "ik_hand_root", {0, 0, 0});
                   r.leaf("ik_hand_root", "ik_hand_gun", r.at("hand_r"));
                   for (const char* s : {"l", "r"}) {
                     const std::string p = std::string("_") + s;
                     r.leaf("ik_foot_root", "ik_foot" + p, r.at("foot" + p));
                     r.leaf("ik_hand_gun", "ik_hand" + p, r.at("hand" + p));
                     r.leaf("upperarm" + p, "upperarm_twist_01" + p, 0.5 * (r.at("upperarm" + p) + r.at("lowerarm" + p)));
                     r.leaf("lowerarm" + p, "lowerarm_twist_01" + p, 0.5 * (r.at("lowerarm" + p) + r.at("hand" + p)));
                     r.leaf("thigh" + p, "thigh_twist_01" + p, 0.5 * (r.at("thigh" + p) + r.at("calf" + p)));
                     r.leaf("calf" + p, "calf_twist_01" + p, 0.5 * (r.at("calf" + p) + r.at("foot" + p)));
                     r.remove("ball_end" + p);
                     for (const char* f : {"thumb", "index", "middle", "ring", "pinky"}) r.remove(std::string(f) + "_04" + p);
                     for (const char* f : {"index", "middle", "ring", "pinky"}) r.between(std::string(f) + "_01" + p, std::string(f) + "_metacarpal" + p, 0.12);
                   }
                 }});
  return out;
}

struct Retargeted {
  BoundRetargetMap map;
  test::DirectionCheck check;
};

Retargeted retarget_take(const CharacterSkeleton& s, const RetargetMap& detected, const std::string& label) {
  Retargeted out;
  out.map = bind_retarget_map(detected, s, nullptr, label);
  const Motion& take = test::generated_take();
  out.check = test::check_directions(take, s, out.map, retarget(source_drivers(take), s, out.map));
  return out;
}

std::string joint_name(const CharacterSkeleton& s, int j) { return j >= 0 ? s.joints[size_t(j)].name : "(none)"; }

TEST(MapDetection, EveryRigFamilyIsDetectedAndRetargetsWithin3Degrees) {
  for (const Family& family : families()) {
    Rig rig = Rig::mannequin();
    rig.rename(family.rename);
    family.edit(rig);
    const CharacterSkeleton s = rig.build(family.scale, family.turn);
    const RetargetMap detected = detect_retarget_map(s);
    ASSERT_TRUE(detected.detection) << family.name;
    const MapDetection& det = *detected.detection;
    const Retargeted r = retarget_take(s, detected, family.name);
    // Every humanoid bone of the mannequin is found at the family's joint for it.
    const bool cmu = std::string(family.name) == "cmu_bvh";
    int compared = 0;
    for (int b = 0; b < kHumanoidBoneCount; ++b) {
      const auto bone = static_cast<B>(b);
      const std::string expected = family.rename(humanoid_bone_name(bone));
      if (!rig.has(expected)) continue;
      if (cmu && humanoid_bone_info(bone).part == BodyPart::kHand && bone != B::kLeftHand && bone != B::kRightHand) continue;
      ++compared;
      EXPECT_EQ(joint_name(s, r.map[bone]), expected) << family.name << " " << humanoid_bone_name(bone) << "\n" << det.text();
    }
    EXPECT_GE(compared, cmu ? 22 : 52) << family.name;
    EXPECT_EQ(det.method, "names and structure") << family.name;
    EXPECT_GT(det.count(DetectionBasis::kBoth), cmu ? 15 : 40) << family.name << "\n" << det.text();
    EXPECT_GE(det.confidence, 0.8) << family.name << "\n" << det.text();
    EXPECT_LE(r.check.worst_degrees, 3.0) << family.name << ": worst at " << r.check.worst_what;
    EXPECT_GE(r.check.segments, cmu ? 8 : 30) << family.name;
    EXPECT_EQ(test::schema_errors("retarget_detection.schema.json", nlohmann::json::parse(det.to_json().dump())),
              std::vector<std::string>{})
        << family.name;
    std::printf("[ %-20s ] %2d joints, confidence %.2f, %2d bones by both, %2d by structure, %d by name, %zu conflicts; "
                "worst direction error %.4f deg over %d segments\n",
                family.name, s.joint_count(), det.confidence, det.count(DetectionBasis::kBoth), det.count(DetectionBasis::kStructure),
                det.count(DetectionBasis::kName), det.conflicts.size(), r.check.worst_degrees, r.check.segments);
  }
}

TEST(MapDetection, SkeletonsWithoutUsableNamesAreMappedByStructureAlone) {
  const std::vector<std::pair<const char*, std::function<std::string(const std::string&, int)>>> namings = {
      {"empty names", [](const std::string&, int) { return std::string(); }},
      {"generic names", [](const std::string&, int i) { return "joint" + std::to_string(i); }},
  };
  for (const auto& [label, naming] : namings) {
    for (const glm::dquat& turn : {glm::dquat(1, 0, 0, 0), kZUpFacingMinusY, kFacingMinusZ}) {
      const CharacterSkeleton named = Rig::mannequin().build(1.0, turn);
      CharacterSkeleton s = named;
      for (int i = 0; i < s.joint_count(); ++i) s.joints[size_t(i)].name = naming(s.joints[size_t(i)].name, i);
      const RetargetMap detected = detect_retarget_map(s);
      const MapDetection& det = *detected.detection;
      const Retargeted r = retarget_take(s, detected, label);
      EXPECT_EQ(det.method, "structure alone") << label;
      EXPECT_FALSE(det.names_read) << label;
      EXPECT_EQ(det.count(DetectionBasis::kStructure), int(det.bones.size())) << label;
      EXPECT_NE(det.text().find("structure alone"), std::string::npos) << det.text();
      EXPECT_GT(det.confidence, 0.5) << label << "\n" << det.text();
      EXPECT_LT(det.confidence, 0.8) << label;
      for (int b = 0; b < kHumanoidBoneCount; ++b) {
        const auto bone = static_cast<B>(b);
        if (named.find(humanoid_bone_name(bone)))
          EXPECT_EQ(r.map[bone], *named.find(humanoid_bone_name(bone))) << label << " " << humanoid_bone_name(bone) << "\n" << det.text();
      }
      EXPECT_LE(r.check.worst_degrees, 3.0) << label << ": worst at " << r.check.worst_what;
      EXPECT_EQ(r.check.segments, 30) << label;
      std::printf("[ %-20s ] confidence %.2f, worst direction error %.4f deg over %d segments\n", label, det.confidence,
                  r.check.worst_degrees, r.check.segments);
    }
  }
}

TEST(MapDetection, ARobotWithoutHandJointsAndWithFewerBonesKeepsTheRestAtRest) {
  // Fingers straight under the forearm, no neck, three fingers and no toes.
  Rig rig = Rig::mannequin();
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    rig.remove(s + "Hand");
    rig.remove_subtree(s + "RingProximal");
    rig.remove_subtree(s + "MiddleProximal");
    rig.remove_subtree(s + "Toes");
  }
  rig.remove("neck");
  rig.rename([](const std::string& v) {
    const auto [side, rest] = split(v);
    int f = 0, k = 0;
    if (finger_of(rest, f, k)) return "claw_" + std::to_string(f) + "_" + std::to_string(k) + "_" + side;
    static const std::map<std::string, std::string> m = {{"Shoulder", "shoulder"}, {"UpperArm", "upperarm"}, {"LowerArm", "forearm"},
                                                         {"UpperLeg", "thigh"}, {"LowerLeg", "shin"}, {"Foot", "foot"}};
    if (!side.empty()) return m.count(rest) ? m.at(rest) + "_" + side : v;
    return "robot_" + rest;
  });
  const CharacterSkeleton s = rig.build();
  const RetargetMap detected = detect_retarget_map(s);
  const MapDetection& det = *detected.detection;
  const Retargeted r = retarget_take(s, detected, "robot");
  for (bool left : {true, false}) {
    const std::string side = left ? "_l" : "_r";
    EXPECT_TRUE(r.map.hand_folded(left)) << det.text();
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftHand : B::kRightHand]), "forearm" + side) << det.text();
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftLowerArm : B::kRightLowerArm]), "forearm" + side);
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftUpperArm : B::kRightUpperArm]), "upperarm" + side);
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftThumbMetacarpal : B::kRightThumbMetacarpal]), "claw_0_0" + side) << det.text();
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftIndexProximal : B::kRightIndexProximal]), "claw_1_0" + side) << det.text();
    EXPECT_EQ(joint_name(s, r.map[left ? B::kLeftLittleProximal : B::kRightLittleProximal]), "claw_4_0" + side) << det.text();
    EXPECT_EQ(r.map[left ? B::kLeftMiddleProximal : B::kRightMiddleProximal], -1);
    EXPECT_EQ(r.map[left ? B::kLeftToes : B::kRightToes], -1);
  }
  EXPECT_EQ(joint_name(s, r.map[B::kHead]), "robot_head");
  EXPECT_EQ(r.map[B::kNeck], -1);
  EXPECT_NE(det.text().find("no hand joint"), std::string::npos) << det.text();
  EXPECT_NE(r.map.report.text().find("no hand joint"), std::string::npos) << r.map.report.text();
  EXPECT_LE(r.check.worst_degrees, 3.0) << "worst at " << r.check.worst_what;
  // 2 × (clavicle, upper arm, forearm to the claws, 3 × 2 claw segments), head; no neck, so no spine segment.
  EXPECT_EQ(r.check.segments, 2 * 9 + 1);
  std::printf("[ robot ] confidence %.2f, worst direction error %.4f deg over %d segments\n", det.confidence,
              r.check.worst_degrees, r.check.segments);
}

TEST(MapDetection, NamesInTheWrongPlaceAreOverruledAndReported) {
  // A prop joint named like a hand under the head, and the upper arm's name on a twist joint.
  Rig rig = Rig::mannequin();
  rig.rename([](const std::string& v) { return v == "leftHand" ? "leftWristJoint" : v; });
  rig.leaf("head", "hand.L", rig.at("head") + glm::dvec3(0.05, 0.1, 0.1));
  const CharacterSkeleton s = rig.build();
  const RetargetMap detected = detect_retarget_map(s);
  const MapDetection& det = *detected.detection;
  const BoundRetargetMap map = bind_retarget_map(detected, s, nullptr, "prop");
  EXPECT_EQ(joint_name(s, map[B::kLeftHand]), "leftWristJoint") << det.text();
  bool reported = false;
  for (const std::string& c : det.conflicts) reported = reported || c.find("'hand.L' reads as leftHand") != std::string::npos;
  EXPECT_TRUE(reported) << det.text();
  EXPECT_LT(det.confidence, 1.0);
  const nlohmann::json j = nlohmann::json::parse(det.to_json().dump());
  EXPECT_EQ(test::schema_errors("retarget_detection.schema.json", j), std::vector<std::string>{});
  EXPECT_EQ(j["bones"][0]["bone"], "hips");
  EXPECT_EQ(j["bones"][0]["by"], "both");
}

TEST(MapDetection, AFaceRigOfHundredsOfJointsIsDetectedQuickly) {
  Rig rig = Rig::mannequin();
  const glm::dvec3 head = rig.at("head");
  for (int i = 0; i < 600; ++i)
    rig.leaf("head", "face_" + std::to_string(i), head + glm::dvec3(0.001 * (i % 40) - 0.02, 0.05 + 0.001 * (i / 40), 0.09));
  std::string parent = "head";
  for (int i = 0; i < 100; ++i) {
    rig.leaf(parent, "hair_" + std::to_string(i), head + glm::dvec3(0, 0.2 - 0.004 * i, -0.1));
    parent = "hair_" + std::to_string(i);
  }
  const CharacterSkeleton s = rig.build();
  const auto start = std::chrono::steady_clock::now();
  const RetargetMap detected = detect_retarget_map(s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0);
  EXPECT_EQ(joint_name(s, bind_retarget_map(detected, s, nullptr, "face rig")[B::kHead]), "head") << detected.detection->text();
  std::printf("[ face rig ] %d joints detected in %.3f s\n", s.joint_count(), seconds);
}

TEST(MapDetection, ShapesThatAreNoHumanoidAreRefusedNamingWhatIsMissing) {
  // A chain of joints: no arms, no legs.
  CharacterSkeleton snake;
  for (int i = 0; i < 12; ++i) {
    CharacterJoint j;
    j.name = "segment" + std::to_string(i);
    j.parent = i - 1;
    j.translation = glm::dvec3(0, 0, i ? 0.2 : 0.0);
    snake.joints.push_back(j);
  }
  const RetargetMap detected = detect_retarget_map(snake);
  EXPECT_EQ(detected.detection->method, "names alone");
  EXPECT_EQ(detected.detection->confidence, 0.0);
  try {
    bind_retarget_map(detected, snake, nullptr, "snake.glb");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("snake.glb: no humanoid skeleton found with map 'auto': missing hips"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace c2g2
