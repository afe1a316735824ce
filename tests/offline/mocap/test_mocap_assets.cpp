// The importers on the real captures in ../shared/assets/mocap (SOURCE.md
// there describes both files).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "mocap/bvh_reader.h"
#include "mocap/mocap_import.h"
#include "mocap/smplx_npz.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

JointMap preset(const std::string& name) {
  return parse_joint_map(nlohmann::json::parse(read_file(test::schema_path("joint_maps/" + name), 1 << 20)), name);
}
glm::dvec3 bone_vec(const Motion& m, int64_t frame, int bone) {
  const float* v = m.dirs.data() + (static_cast<size_t>(frame) * 42 + static_cast<size_t>(bone)) * 3;
  return {v[0], v[1], v[2]};
}
double degrees_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / M_PI;
}

const char* kPymo = "/mocap/pymo_emotional_walk/AV_8Walk_Meredith_HVHA_Rep1.bvh";
const char* kBeat2 = "/mocap/beat2_2_scott_0_1_1/2_scott_0_1_1.npz";

TEST(MocapAssets, PymoBvhParsesAsDescribed) {
  C2G2_ASSETS_OR_SKIP(assets);
  const Bvh bvh = read_bvh(assets + kPymo);
  EXPECT_EQ(bvh.joints.size(), 23u + 7u);
  EXPECT_EQ(std::count_if(bvh.joints.begin(), bvh.joints.end(), [](const BvhJoint& j) { return j.end_site; }), 7);
  EXPECT_EQ(bvh.channel_count, 72);
  EXPECT_EQ(bvh.frames, 1064);
  EXPECT_NEAR(bvh.frame_time, 0.008333, 1e-9);
  EXPECT_EQ(bvh.joints[0].name, "Hips");
  EXPECT_EQ(bvh.joints[0].offset, glm::dvec3(11.2666, 35.4190, -54.3259));
  EXPECT_EQ(bvh.joints[0].channels.size(), 6u);
  const SourceSkeleton s = bvh.skeleton();
  ASSERT_TRUE(s.find("Head") && s.find("Spine") && s.find("LeftHandThumb1") && s.find("Head_EndSite"));
  EXPECT_EQ(s.parents[static_cast<size_t>(*s.find("Head"))], *s.find("Spine"));

  // Forward kinematics keeps every bone at its OFFSET length, in every frame.
  SourcePose pose;
  for (int64_t f : {int64_t(0), int64_t(500), bvh.frames - 1}) {
    bvh_pose(bvh, f, pose);
    for (size_t j = 1; j < bvh.joints.size(); ++j) {
      const double bone = glm::length(pose.positions[j] - pose.positions[static_cast<size_t>(bvh.joints[j].parent)]);
      EXPECT_NEAR(bone, glm::length(bvh.joints[j].offset), 1e-9) << bvh.joints[j].name << " frame " << f;
    }
  }
  // Standing and walking on a floor at y ≈ 0 (inches): the lower toe is
  // always within 2 in of it, the head about 5 ft up.
  const std::vector<double> p = bvh_world_positions(bvh);
  const size_t nj = bvh.joints.size();
  const size_t ltoe = static_cast<size_t>(*s.find("LeftToeBase_EndSite"));
  const size_t rtoe = static_cast<size_t>(*s.find("RightToeBase_EndSite"));
  const size_t head = static_cast<size_t>(*s.find("Head_EndSite"));
  double max_low_toe = -1e9, min_low_toe = 1e9, min_head = 1e9;
  for (int64_t f = 0; f < bvh.frames; ++f) {
    const double low = std::min(p[(f * nj + ltoe) * 3 + 1], p[(f * nj + rtoe) * 3 + 1]);
    max_low_toe = std::max(max_low_toe, low);
    min_low_toe = std::min(min_low_toe, low);
    min_head = std::min(min_head, p[(f * nj + head) * 3 + 1]);
  }
  EXPECT_GT(min_low_toe, -2.0);
  EXPECT_LT(max_low_toe, 4.0);
  EXPECT_GT(min_head * 0.0254, 1.4);
  EXPECT_LT(min_head * 0.0254, 1.9);
}

TEST(MocapAssets, PymoBvhImportsAsTedExpressive) {
  C2G2_ASSETS_OR_SKIP(assets);
  const Motion m = import_mocap(assets + kPymo, preset("bvh_pymo.json"));
  EXPECT_EQ(m.frames, 133);  // 1064 frames at 120 fps, every 8th
  EXPECT_EQ(m.fps, 15.0);
  EXPECT_NE(m.provenance.at("approximated_joints").find("right_thumb_3"), std::string::npos);
  double worst_spine = 0;
  for (int64_t f = 0; f < m.frames; ++f) worst_spine = std::max(worst_spine, degrees_between(bone_vec(m, f, 0), {0, -1, 0}));
  EXPECT_LT(worst_spine, 30);  // passes the official spine-angle filter
  // While walking the arms hang: both forearms point down (+y).
  EXPECT_GT(bone_vec(m, 60, 4).y, 0.7);
  EXPECT_GT(bone_vec(m, 60, 21).y, 0.7);
  // The left shoulder is on the character's left: in TED Expressive that is
  // +x only when facing the camera, so compare with the nose direction.
  const glm::dvec3 across = bone_vec(m, 0, 1) - bone_vec(m, 0, 2);
  const glm::dvec3 facing = glm::cross(across, glm::dvec3(0, -1, 0));  // left × up = forward
  EXPECT_GT(glm::dot(facing, bone_vec(m, 0, 37)), 0);
}

TEST(MocapAssets, Beat2SmplxParsesAsDescribed) {
  C2G2_ASSETS_OR_SKIP(assets);
  const SmplxMotion take = read_smplx_npz(assets + kBeat2);
  EXPECT_EQ(take.frames, 1906);
  EXPECT_EQ(take.fps, 30);
  for (const char* key : {"poses", "trans", "betas", "expressions", "mocap_frame_rate"})
    EXPECT_NE(std::find(take.keys.begin(), take.keys.end(), key), take.keys.end()) << key;
  double min_y = 1e9, max_y = -1e9;
  for (int64_t f = 0; f < take.frames; ++f) {
    min_y = std::min(min_y, take.trans[3 * f + 1]);
    max_y = std::max(max_y, take.trans[3 * f + 1]);
  }
  EXPECT_GT(min_y, 1.0);
  EXPECT_LT(max_y, 1.4);
  // Fingers are captured: right-hand columns 120..164 move.
  double right_hand = 0;
  for (int64_t f = 0; f < take.frames; ++f)
    for (int c = 120; c < 165; ++c) right_hand = std::max(right_hand, std::abs(take.poses[f * 165 + c]));
  EXPECT_GT(right_hand, 1.0);
}

TEST(MocapAssets, Beat2SmplxImportsAsTedExpressive) {
  C2G2_ASSETS_OR_SKIP(assets);
  const Motion m = import_mocap(assets + kBeat2, preset("smplx.json"));
  EXPECT_EQ(m.frames, 953);  // 1906 frames at 30 fps, every other one
  EXPECT_EQ(m.provenance.count("approximated_joints"), 0u);
  double spine_sum = 0, spine_max = 0;
  for (int64_t f = 0; f < m.frames; ++f) {
    const double a = degrees_between(bone_vec(m, f, 0), {0, -1, 0});
    spine_sum += a;
    spine_max = std::max(spine_max, a);
  }
  // Upright in TED's y-down frame: the official spine filter (mean < 20°)
  // passes; the speaker leans at times, as real speakers do.
  EXPECT_LT(spine_sum / m.frames, 20);
  EXPECT_LT(spine_max, 45);
  // A speaker facing the capture's +z faces the TED camera: the nose points −z.
  EXPECT_LT(bone_vec(m, 0, 37).z, 0);
  EXPECT_GT(bone_vec(m, 0, 1).x, 0.5);  // left shoulder on +x

  // The hands move (wrist variance as in the official static-motion filter)
  // and the fingers bend: the index tip bone leaves the straight line.
  MocapImportOptions real;
  real.representation = DirRepresentation::kRealLength;
  const Motion r = import_mocap(assets + kBeat2, preset("smplx.json"), real);
  const std::vector<float> joints = r.joint_positions();
  for (int wrist : {6, 7}) {
    double var = 0;
    for (int k = 0; k < 3; ++k) {
      double mean = 0, sq = 0;
      for (int64_t f = 0; f < r.frames; ++f) mean += joints[(f * 43 + wrist) * 3 + k];
      mean /= r.frames;
      for (int64_t f = 0; f < r.frames; ++f) sq += std::pow(joints[(f * 43 + wrist) * 3 + k] - mean, 2);
      var += sq / r.frames;
    }
    EXPECT_GT(var, 0.0014) << "wrist " << wrist;
  }
  double max_bend = 0;
  for (int64_t f = 0; f < m.frames; ++f) max_bend = std::max(max_bend, degrees_between(bone_vec(m, f, 22), bone_vec(m, f, 23)));
  EXPECT_GT(max_bend, 20);
}

}  // namespace
}  // namespace c2g2
