// Resampling, joint maps (file format, presets, axes, rules, the mean-hand
// fallback) and the import pipeline on synthetic BVH files.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "mocap/joint_map.h"
#include "mocap/mocap_import.h"
#include "mocap/resample.h"
#include "motion/skeleton.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using json = nlohmann::json;

const SkeletonSpec& ted() { return skeleton_spec(SkeletonKind::kTedExpressive); }

// ---------------------------------------------------------------- resample

TEST(MocapResample, HalvesThirtyFpsByTakingEveryOtherFrame) {
  std::vector<float> v = {0, 10, 1, 11, 2, 12, 3, 13, 4, 14, 5, 15};  // 6 frames × 2
  const Resampled r = resample_linear(v.data(), 6, 2, 6 / 30.0, 15);
  ASSERT_EQ(r.frames, 3);
  EXPECT_EQ(r.values, (std::vector<float>{0, 10, 2, 12, 4, 14}));
}

TEST(MocapResample, InterpolatesAndExtrapolatesLikeTheOfficialCode) {
  // 25 fps → 15: samples at 0, 5/3, 10/3; the last lies past frame 3 and
  // extends the final segment.
  std::vector<float> v = {0, 1, 4, 9};
  const Resampled r = resample_linear(v.data(), 4, 1, 4 / 25.0, 15);
  ASSERT_EQ(r.frames, 3);
  EXPECT_FLOAT_EQ(r.values[0], 0);
  EXPECT_FLOAT_EQ(r.values[1], 1 + 2.0f / 3 * 3);
  EXPECT_FLOAT_EQ(r.values[2], 9 + 1.0f / 3 * 5);
}

TEST(MocapResample, CountsMatchNumpyArange) {
  std::vector<float> v(1065, 0.0f);  // enough for the largest frame count below
  EXPECT_EQ(resample_linear(v.data(), 1064, 1, 1064 / 120.0, 15).frames, 133);  // step 8
  EXPECT_EQ(resample_linear(v.data(), 1063, 1, 1063 / 120.0, 15).frames, 133);
  EXPECT_EQ(resample_linear(v.data(), 1065, 1, 1065 / 120.0, 15).frames, 134);
  EXPECT_EQ(resample_linear(v.data(), 7, 1, 7 / 10.0, 15).frames, 11);  // upsampling, step 2/3
  EXPECT_EQ(resample_linear(v.data(), 1, 1, 0.1, 15).frames, 1);
  EXPECT_THROW(resample_linear(v.data(), 4, 1, 0, 15), Error);
  EXPECT_THROW(resample_linear(v.data(), 4, 1, 1, -15), Error);
}

// ---------------------------------------------------------------- joint maps

json preset(const std::string& name) { return json::parse(read_file(test::schema_path("joint_maps/" + name), 1 << 20)); }

TEST(JointMapFile, PresetsMatchTheSchemaAndParse) {
  for (const char* name : {"bvh_pymo.json", "bvh_mixamo.json", "smplx.json"}) {
    const json doc = preset(name);
    EXPECT_EQ(test::schema_errors("joint_map.schema.json", doc), std::vector<std::string>{}) << name;
    const JointMap map = parse_joint_map(doc, name);
    EXPECT_EQ(map.rules.size(), 43u) << name;
  }
  const JointMap pymo = parse_joint_map(preset("bvh_pymo.json"), "pymo");
  EXPECT_DOUBLE_EQ(pymo.metres_per_unit, 0.0254);
  EXPECT_EQ(pymo.approximated_joints().size(), 30u);
  EXPECT_EQ(pymo.approximated_joints().front(), "left_index_1");
  EXPECT_TRUE(parse_joint_map(preset("smplx.json"), "smplx").approximated_joints().empty());
}

json minimal_map() { return preset("smplx.json"); }

void expect_map_error(const json& doc, const std::string& fragment) {
  try {
    parse_joint_map(doc, "map.json");
    ADD_FAILURE() << "accepted; expected '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  // The schema must reject the same documents, except what only code checks.
  if (fragment.find("sum to") == std::string::npos && fragment.find("perpendicular") == std::string::npos &&
      fragment.find("finger") == std::string::npos)
    EXPECT_FALSE(test::schema_errors("joint_map.schema.json", doc).empty()) << fragment;
}

TEST(JointMapFile, RejectsWhatItCannotUse) {
  json d = minimal_map();
  d["format"] = "other";
  expect_map_error(d, "format");
  d = minimal_map();
  d["joints"].erase("left_ear");
  expect_map_error(d, "no rule for TED joint 'left_ear'");
  d = minimal_map();
  d["joints"]["tail"] = "x";
  expect_map_error(d, "'tail' is not a TED Expressive joint");
  d = minimal_map();
  d["source"]["units"] = "furlong";
  expect_map_error(d, "source.units");
  d = minimal_map();
  d["source"]["up"] = "y";
  expect_map_error(d, "source.up");
  d = minimal_map();
  d["source"]["forward"] = "-y";
  expect_map_error(d, "perpendicular");
  d = minimal_map();
  d["joints"]["neck"] = {{"blend", {{{"joint", "neck"}, {"weight", 0.5}}, {{"joint", "head"}, {"weight", 0.6}}}}};
  expect_map_error(d, "weights sum to 1.1");
  d = minimal_map();
  d["joints"]["neck"] = {{"joint", "neck"}, {"attached", {{"joint", "head"}, {"offset", {0, 0, 0}}}}};
  expect_map_error(d, "exactly one of");
  d = minimal_map();
  d["joints"]["nose"] = {{"attached", {{"joint", "head"}, {"offset", {0, 0}}}}};
  expect_map_error(d, "joints.nose.attached.offset");
  d = minimal_map();
  d["joints"]["nose"] = {{"fallback", "mean_hand"}};
  expect_map_error(d, "only to finger joints");
  d = minimal_map();
  d["joints"]["spine"] = "";
  expect_map_error(d, "joints.spine");
}

TEST(JointMapFile, AxesBecomeTedAxes) {
  json d = minimal_map();
  JointMap m = parse_joint_map(d, "m");
  // Y up, facing +z, right-handed: left is +x; TED is x left, y down, z back.
  EXPECT_EQ(m.to_ted({1, 2, 3}), glm::dvec3(1, -2, -3));
  d["source"] = {{"units", "cm"}, {"up", "+z"}, {"forward", "-y"}, {"handedness", "right"}};  // Blender-like
  m = parse_joint_map(d, "m");
  EXPECT_EQ(m.left, glm::dvec3(1, 0, 0));
  const glm::dvec3 t = m.to_ted({100, 200, 300});
  EXPECT_NEAR(t.x, 1, 1e-12);
  EXPECT_NEAR(t.y, -3, 1e-12);  // up 3 m
  EXPECT_NEAR(t.z, 2, 1e-12);   // +y is 2 m behind
  d["source"] = {{"units", "m"}, {"up", "+y"}, {"forward", "+z"}, {"handedness", "left"}};  // Unity-like
  m = parse_joint_map(d, "m");
  EXPECT_EQ(m.left, glm::dvec3(-1, 0, 0));
}

// A map onto a three-joint source that exercises every rule kind.
TEST(JointMapRules, BlendAlongAttachedAndMeanHand) {
  json d = minimal_map();
  for (auto& [name, rule] : d["joints"].items()) rule = "A";
  d["joints"]["neck"] = {{"blend", {{{"joint", "A"}, {"weight", 0.25}}, {{"joint", "B"}, {"weight", 0.75}}}}};
  d["joints"]["left_shoulder"] = {{"along", {{"from", "A"}, {"to", "B"}, {"t", 2}}}};
  d["joints"]["nose"] = {{"attached", {{"joint", "B"}, {"offset", {0, 0, 1}}}}};
  d["joints"]["left_elbow"] = "A";
  d["joints"]["left_wrist"] = "C";
  for (const char* f : {"index", "middle", "pinky", "ring", "thumb"})
    for (int i = 1; i <= 3; ++i) d["joints"][std::string("left_") + f + "_" + std::to_string(i)] = {{"fallback", "mean_hand"}};
  const JointMap map = parse_joint_map(d, "rules");
  EXPECT_EQ(map.approximated_joints().size(), 15u);

  SourceSkeleton skeleton{{"A", "B", "C"}, {-1, 0, 1}};
  SourcePose pose;
  pose.positions = {{0, 0, 0}, {0, 4, 0}, {0.66, 0, 0}};
  // B is turned 90° about x: its local +z points along −y.
  glm::dmat3 rx(1.0);
  rx[1] = {0, 0, 1};
  rx[2] = {0, -1, 0};
  pose.rotations = {glm::dmat3(1.0), rx, glm::dmat3(1.0)};
  std::vector<float> out(43 * 3);
  BoundJointMap(map, skeleton).apply(pose, out.data());
  auto joint = [&](const char* name) {
    const int j = ted().joint_index(name);
    return glm::dvec3(out[3 * j], out[3 * j + 1], out[3 * j + 2]);
  };
  EXPECT_NEAR(joint("neck").y, -3, 1e-6);           // 0.75 · 4 up
  EXPECT_NEAR(joint("left_shoulder").y, -8, 1e-6);  // twice A→B
  EXPECT_NEAR(joint("nose").y, -3, 1e-6);           // 4 up, then 1 down
  EXPECT_NEAR(joint("nose").z, 0, 1e-6);

  // The forearm A→C is twice TED's and points along +x; the mean hand is
  // turned onto it, so each finger bone keeps its angle to the forearm and
  // has twice its TED length.
  const int forearm_bone = 4;  // left_elbow → left_wrist
  const float* mf = ted().mean_dir_vec.data() + 3 * forearm_bone;
  const glm::dvec3 mean_forearm = glm::normalize(glm::dvec3(mf[0], mf[1], mf[2]));
  for (int b = 5; b <= 19; ++b) {
    const Bone& bone = ted().bones[static_cast<size_t>(b)];
    const glm::dvec3 v = glm::dvec3(out[3 * bone.child], out[3 * bone.child + 1], out[3 * bone.child + 2]) -
                         glm::dvec3(out[3 * bone.parent], out[3 * bone.parent + 1], out[3 * bone.parent + 2]);
    const float* m = ted().mean_dir_vec.data() + 3 * b;
    const glm::dvec3 mean = glm::normalize(glm::dvec3(m[0], m[1], m[2]));
    EXPECT_NEAR(glm::length(v), 2 * bone.length, 1e-6) << b;
    EXPECT_NEAR(glm::dot(glm::normalize(v), glm::dvec3(1, 0, 0)), glm::dot(mean, mean_forearm), 1e-6) << b;
  }
  // The right hand still maps to A itself.
  EXPECT_EQ(joint("right_index_3"), glm::dvec3(0, 0, 0));

  SourceSkeleton other{{"A", "B"}, {-1, 0}};
  try {
    BoundJointMap(map, other);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("needs source joint 'C'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("it has: A, B"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- import

// The PyMO preset's joints in a T-pose (inches, y up, facing +z), 30 fps.
// Frame 1 raises the left upper arm (Zrotation 90 on LeftArm).
std::string pymo_like_bvh(int frames) {
  std::string t =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 35 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n"
      "JOINT Spine\n{\nOFFSET 0 8 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n"
      "JOINT Head\n{\nOFFSET 0 14 0\nCHANNELS 3 Xrotation Yrotation Zrotation\nEnd Site\n{\nOFFSET 0 4 0\n}\n}\n";
  for (const char* side : {"Left", "Right"}) {
    const std::string s = side, x = s == "Left" ? "" : "-";
    t += "JOINT " + s + "Shoulder\n{\nOFFSET 0 10 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
    t += "JOINT " + s + "Arm\n{\nOFFSET " + x + "7 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
    t += "JOINT " + s + "ForeArm\n{\nOFFSET " + x + "11 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
    t += "JOINT " + s + "Hand\n{\nOFFSET " + x + "8 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
    t += "End Site\n{\nOFFSET " + x + "4 0 0\n}\n}\n}\n}\n}\n";
  }
  t += "}\n}\nMOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0333333333333\n";
  const int channels = 6 + 3 * 2 + 2 * 4 * 3;
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < channels; ++c) {
      const bool raise = f % 2 == 1 && c == 6 + 3 * 2 + 3 + 2;  // LeftArm Zrotation
      t += (c ? " " : "") + std::string(raise ? "90" : c == 1 ? "35" : "0");
    }
    t += "\n";
  }
  return t;
}

glm::dvec3 bone_vec(const Motion& m, int64_t frame, int bone) {
  const float* v = m.dirs.data() + (static_cast<size_t>(frame) * 42 + static_cast<size_t>(bone)) * 3;
  return {v[0], v[1], v[2]};
}

void expect_dir(const glm::dvec3& got, const glm::dvec3& want, const std::string& what, double tol = 1e-5) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << what << " axis " << k;
}

TEST(MocapImport, BvhTPoseBecomesTedDirections) {
  const std::string dir = test::temp_dir("mocap_import");
  const std::string path = dir + "/tpose.BVH";
  write_file_atomic(path, pymo_like_bvh(10));
  const JointMap map = parse_joint_map(preset("bvh_pymo.json"), "bvh_pymo.json");

  const Motion unit = import_mocap(path, map);
  EXPECT_EQ(unit.skeleton, SkeletonKind::kTedExpressive);
  EXPECT_EQ(unit.representation, DirRepresentation::kUnit);
  EXPECT_EQ(unit.fps, 15.0);
  EXPECT_EQ(unit.frames, 5);  // 10 frames at 30 fps, every other one
  EXPECT_EQ(unit.provenance.at("source_format"), "bvh");
  EXPECT_EQ(unit.provenance.at("joint_map"), "bvh_pymo");
  EXPECT_EQ(unit.provenance.at("source_frames"), "10");
  EXPECT_EQ(unit.provenance.at("approximated_joints").rfind("left_index_1,left_index_2,", 0), 0u);
  // Resampled frames 0, 2, 4, … are all rest frames (the raise is on odd ones).
  expect_dir(bone_vec(unit, 0, 0), {0, -1, 0}, "spine→neck up is −y");
  expect_dir(bone_vec(unit, 0, 3), {1, 0, 0}, "left upper arm at +x");
  expect_dir(bone_vec(unit, 0, 20), {-1, 0, 0}, "right upper arm at −x");
  expect_dir(bone_vec(unit, 0, 4), {1, 0, 0}, "left forearm");
  const glm::dvec3 nose = bone_vec(unit, 0, 37);
  EXPECT_LT(nose.y, -0.5);  // up
  EXPECT_LT(nose.z, -0.5);  // forward is −z in TED Expressive
  EXPECT_NEAR(nose.x, 0, 1e-6);
  EXPECT_GT(bone_vec(unit, 0, 39).x, 0.3);  // nose → left eye goes left
  for (size_t i = 0; i < unit.dirs.size(); i += 3)
    EXPECT_NEAR(glm::length(glm::dvec3(unit.dirs[i], unit.dirs[i + 1], unit.dirs[i + 2])), 1, 1e-5);

  MocapImportOptions real;
  real.representation = DirRepresentation::kRealLength;
  const Motion r = import_mocap(path, map, real);
  EXPECT_EQ(r.representation, DirRepresentation::kRealLength);
  EXPECT_EQ(r.provenance.count("bone_lengths"), 0u);  // the source's own
  EXPECT_NEAR(glm::length(bone_vec(r, 0, 0)), 10 * 0.0254, 1e-6);  // Spine → shoulder base
  EXPECT_NEAR(glm::length(bone_vec(r, 0, 3)), 11 * 0.0254, 1e-6);
  EXPECT_NEAR(glm::length(bone_vec(r, 0, 4)), 8 * 0.0254, 1e-6);
  // Mean-hand fingers scale with this forearm.
  EXPECT_NEAR(glm::length(bone_vec(r, 0, 5)), 0.137 * 8 * 0.0254 / 0.33, 1e-6);

  real.bone_lengths.assign(42, 0.5);
  const Motion fixed = import_mocap(path, map, real);
  EXPECT_EQ(fixed.provenance.at("bone_lengths"), "user supplied");
  EXPECT_NEAR(glm::length(bone_vec(fixed, 2, 17)), 0.5, 1e-6);

  // At 30 fps output every source frame survives: frame 1 raises the arm.
  MocapImportOptions native;
  native.target_fps = 30;
  const Motion all = import_mocap(path, map, native);
  EXPECT_EQ(all.frames, 10);
  expect_dir(bone_vec(all, 1, 3), {0, -1, 0}, "raised left upper arm points up");
  expect_dir(bone_vec(all, 1, 20), {-1, 0, 0}, "right arm stays");
}

TEST(MocapImport, ListsJointsAndRejectsBadInput) {
  const std::string dir = test::temp_dir("mocap_list");
  const std::string path = dir + "/tpose.bvh";
  write_file_atomic(path, pymo_like_bvh(2));
  const SourceSkeleton s = list_mocap_joints(path);
  ASSERT_EQ(s.joint_names.size(), 14u);
  EXPECT_EQ(s.joint_names[3], "Head_EndSite");
  EXPECT_EQ(s.parents[3], 2);

  const JointMap map = parse_joint_map(preset("bvh_pymo.json"), "bvh_pymo.json");
  EXPECT_THROW(import_mocap(dir + "/take.fbx", map), Error);
  EXPECT_EQ(mocap_format_for_path("A.NPZ"), MocapFormat::kSmplxNpz);
  MocapImportOptions o;
  o.target_fps = 0;
  EXPECT_THROW(import_mocap(path, map, o), Error);
  o = {};
  o.bone_lengths = {1, 2};
  EXPECT_THROW(import_mocap(path, map, o), Error);
  // A map naming joints the file lacks.
  const JointMap smplx = parse_joint_map(preset("smplx.json"), "smplx.json");
  try {
    import_mocap(path, smplx);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs source joint 'spine3'"), std::string::npos) << e.what();
  }
  // A source rate override changes the resampling.
  o = {};
  o.source_fps = 15;
  EXPECT_EQ(import_mocap(path, map, o).frames, 2);
}

}  // namespace
}  // namespace c2g2
