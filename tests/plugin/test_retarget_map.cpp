// Retarget map files, the presets, and auto-detection on skeletons made in
// code with the naming conventions of common rigs.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "mannequin/mannequin.h"
#include "retarget/map_detection.h"
#include "retarget/retarget_presets.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;
using json = nlohmann::json;

std::string parse_error(const json& doc) {
  try {
    parse_retarget_map(doc, "map.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

json minimal() { return {{"format", "c2g2-retarget-map"}, {"format_version", 1}, {"name", "m"}, {"bones", {{"hips", "Hips"}}}}; }

// A humanoid skeleton built from the mannequin's layout with every joint
// renamed by `rename(vrm_name)`; joints it maps to "" are dropped from the
// name check but kept in the hierarchy under a neutral name.
CharacterSkeleton renamed_mannequin(const std::function<std::string(const std::string&)>& rename) {
  CharacterSkeleton s = default_character().skeleton;
  for (CharacterJoint& j : s.joints) {
    const std::string n = rename(j.name);
    j.name = n.empty() ? "extra_" + j.name.substr(0, 3) + std::to_string(&j - s.joints.data()) : n;
  }
  return s;
}

std::string cap(std::string s) {
  s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

TEST(RetargetMap, EveryPresetIsValidAgainstTheSchemaAndParses) {
  for (const std::string& name : retarget_preset_names()) {
    const json doc = json::parse(read_file(test::schema_path("retarget_maps/" + name + ".json"), 1 << 20));
    EXPECT_EQ(test::schema_errors("retarget_map.schema.json", doc), std::vector<std::string>{}) << name;
    const RetargetMap map = retarget_preset(name);
    EXPECT_EQ(map.name, name);
  }
  EXPECT_EQ(retarget_preset_names(), (std::vector<std::string>{"mixamo", "ready_player_me", "unreal_mannequin", "vrm0", "vrm1"}));
  const RetargetMap ue = retarget_preset("unreal_mannequin");
  EXPECT_EQ(ue.bones.at(B::kLeftIndexProximal), "index_01_l");
  EXPECT_EQ(ue.bones.at(B::kHips), "pelvis");
  EXPECT_EQ(retarget_preset("mixamo").prefix, "mixamorig:");
  EXPECT_EQ(*retarget_preset("vrm0").forward, glm::dvec3(0, 0, -1));
}

TEST(RetargetMap, ParseErrorsNameTheFieldAndTheProblem) {
  json d = minimal();
  EXPECT_EQ(parse_error(d), "no error");
  d["colour"] = "red";
  EXPECT_EQ(parse_error(d), "map.json: colour: unknown field");
  d = minimal();
  d["bones"]["leftArm"] = "LeftArm";
  EXPECT_EQ(parse_error(d), "map.json: bones.leftArm: 'leftArm' is not a VRM 1.0 humanoid bone name");
  d = minimal();
  d["bones"]["spine"] = "Hips";
  EXPECT_EQ(parse_error(d), "map.json: bones.spine: joint 'Hips' is mapped to two bones");
  d = minimal();
  d["up"] = "+y";
  d["forward"] = "-y";
  EXPECT_EQ(parse_error(d), "map.json: up/forward: must be perpendicular");
  d["forward"] = "north";
  EXPECT_EQ(parse_error(d), "map.json: forward: must be \"auto\" or one of +x -x +y -y +z -z, got \"north\"");
  d = minimal();
  d["format_version"] = 2;
  EXPECT_EQ(parse_error(d), "map.json: format_version: 2 is not supported (this SDK reads 1)");
  d = minimal();
  d["twist"] = {{"leftHand", "spin"}};
  EXPECT_NE(parse_error(d).find("map.json: twist.leftHand: must be one of"), std::string::npos);
  d = minimal();
  d["rest_corrections"] = {{"leftHand", {{"rotate_deg", {0, 400, 0}}}}};
  EXPECT_EQ(parse_error(d), "map.json: rest_corrections.leftHand.rotate_deg: angles must lie in [-360, 360]");
  EXPECT_THROW(read_retarget_map(test::temp_dir("maps") + "/absent.json"), Error);
}

TEST(RetargetMap, DetectionReadsCommonNamingConventions) {
  // Names for each convention from the VRM name of a mannequin joint.
  auto vroid = [](const std::string& v) {  // "J_Bip_L_UpperArm", "J_Bip_C_Hips"
    for (const char* side : {"left", "right"})
      if (v.rfind(side, 0) == 0) return std::string("J_Bip_") + (side[0] == 'l' ? "L_" : "R_") + v.substr(std::strlen(side));
    return "J_Bip_C_" + cap(v);
  };
  auto mixamo1 = [](const std::string& v) {  // another namespace than the preset's
    const std::map<std::string, std::string> m = {{"UpperArm", "Arm"}, {"LowerArm", "ForeArm"}, {"UpperLeg", "UpLeg"},
                                                  {"LowerLeg", "Leg"}, {"Toes", "ToeBase"}};
    for (const char* side : {"left", "right"})
      if (v.rfind(side, 0) == 0) {
        std::string rest = v.substr(std::strlen(side));
        if (m.count(rest)) rest = m.at(rest);
        return "mixamorig1:" + cap(side) + rest;
      }
    return "mixamorig1:" + cap(v);
  };
  for (const auto& [convention, rename] :
       std::vector<std::pair<const char*, std::function<std::string(const std::string&)>>>{{"vroid", vroid}, {"mixamorig1", mixamo1}}) {
    const CharacterSkeleton s = renamed_mannequin(rename);
    const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(s), s, nullptr, convention);
    for (B b : {B::kHips, B::kSpine, B::kChest, B::kUpperChest, B::kNeck, B::kHead, B::kLeftShoulder, B::kLeftUpperArm,
                B::kRightLowerArm, B::kRightHand, B::kLeftUpperLeg, B::kRightFoot})
      EXPECT_EQ(map[b] >= 0 ? s.joints[size_t(map[b])].name : "(none)", rename(humanoid_bone_name(b))) << convention;
    EXPECT_EQ(map.report.matched.size(), 52u) << convention << map.report.text();
  }
}

TEST(RetargetMap, PresetsMatchThroughNamespacesAndCase) {
  // Mixamo names in another namespace still bind to the mixamo preset.
  CharacterSkeleton s = default_character().skeleton;
  const RetargetMap mixamo = retarget_preset("mixamo");
  for (const auto& [bone, name] : mixamo.bones) {
    const std::string vrm = humanoid_bone_name(bone);
    for (CharacterJoint& j : s.joints)
      if (j.name == vrm) j.name = "mixamorig7:" + name;
  }
  const BoundRetargetMap map = bind_retarget_map(mixamo, s, nullptr, "renamed");
  EXPECT_EQ(s.joints[size_t(map[B::kLeftUpperArm])].name, "mixamorig7:LeftArm");
  EXPECT_EQ(map.report.missing_bones, (std::vector<std::string>{"leftEye", "rightEye", "jaw"}));
}

TEST(RetargetMap, VrmPresetsReadTheFilesHumanoidExtension) {
  GltfCharacter ch = default_character();
  nlohmann::ordered_json& g = ch.document.json;
  nlohmann::ordered_json vrm1 = nlohmann::ordered_json::object(), vrm0 = nlohmann::ordered_json::array();
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const std::string name = humanoid_bone_name(static_cast<B>(b));
    const auto joint = ch.skeleton.find(name);
    if (!joint) continue;
    const int node = ch.skeleton.joints[size_t(*joint)].node;
    vrm1[name] = {{"node", node}};
    // VRM 0.x calls the thumb joints proximal, intermediate, distal.
    std::string old = name;
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      if (name == s + "ThumbMetacarpal") old = s + "ThumbProximal";
      if (name == s + "ThumbProximal") old = s + "ThumbIntermediate";
    }
    vrm0.push_back({{"bone", old}, {"node", node}});
  }
  g["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"] = vrm1;
  g["extensions"]["VRM"]["humanoid"]["humanBones"] = vrm0;
  const BoundRetargetMap one = bind_retarget_map(retarget_preset("vrm1"), ch.skeleton, &g, "avatar.vrm");
  EXPECT_EQ(ch.skeleton.joints[size_t(one[B::kLeftThumbMetacarpal])].name, "leftThumbMetacarpal");
  EXPECT_EQ(one.report.matched.size(), 52u);
  // The mannequin faces +z, which VRM 0.x forbids (it faces -z): refused as swapped sides.
  try {
    bind_retarget_map(retarget_preset("vrm0"), ch.skeleton, &g, "avatar.vrm");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("avatar.vrm: left and right look swapped"), std::string::npos) << e.what();
  }
  g["extensions"].erase("VRMC_vrm");
  EXPECT_THROW(bind_retarget_map(retarget_preset("vrm1"), ch.skeleton, &g, "avatar.vrm"), Error);
}

TEST(RetargetMap, SwappedSidesAreRefused) {
  // Left and right names exchanged: the toes then point backwards.
  const CharacterSkeleton s = renamed_mannequin([](const std::string& v) {
    if (v.rfind("left", 0) == 0) return "right" + v.substr(4);
    if (v.rfind("right", 0) == 0) return "left" + v.substr(5);
    return v;
  });
  try {
    bind_retarget_map(detect_retarget_map(s), s, nullptr, "mirrored.glb");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "mirrored.glb: left and right look swapped: the toes point backwards for the side named left");
  }
}

}  // namespace
}  // namespace c2g2
