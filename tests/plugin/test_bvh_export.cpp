// BVH export, read back with the SDK's own BVH reader.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "bvh/bvh_export.h"
#include "gltf/gltf_character.h"
#include "mannequin/mannequin.h"
#include "mocap/bvh_reader.h"
#include "plugin_test_support.h"
#include "retarget/retarget_presets.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

int bvh_joint(const Bvh& bvh, const std::string& name) {
  for (size_t i = 0; i < bvh.joints.size(); ++i)
    if (bvh.joints[i].name == name) return int(i);
  ADD_FAILURE() << "no BVH joint " << name;
  return 0;
}

glm::dvec3 at(const std::vector<double>& p, size_t joints, int64_t f, int j) {
  const double* v = p.data() + (size_t(f) * joints + size_t(j)) * 3;
  return {v[0], v[1], v[2]};
}

TEST(BvhExport, TedSkeletonReproducesEveryGeneratedBoneDirection) {
  const Motion& take = test::generated_take();
  const Bvh bvh = parse_bvh(encode_ted_bvh(take), "take.bvh");
  EXPECT_EQ(bvh.frames, take.frames);
  EXPECT_NEAR(bvh.fps(), 15.0, 1e-4);
  const SkeletonSpec& spec = take.spec();
  // Where each TED joint lies in the BVH: a joint with one bone keeps its
  // name; one with several is the start of each "<joint>_to_<child>"; a
  // leaf is the End Site of the bone that ends there.
  std::vector<int> outgoing(size_t(spec.joint_count()), 0);
  for (const Bone& b : spec.bones) ++outgoing[size_t(b.parent)];
  std::vector<std::string> name_of(size_t(spec.joint_count()));
  std::vector<std::string> bone_node(spec.bones.size());
  for (size_t b = 0; b < spec.bones.size(); ++b) {
    const Bone& bone = spec.bones[b];
    const std::string& p = spec.joint_names[size_t(bone.parent)];
    bone_node[b] = outgoing[size_t(bone.parent)] == 1 && bone.parent != 0 ? p : p + "_to_" + spec.joint_names[size_t(bone.child)];
    name_of[size_t(bone.parent)] = bone_node[b];
  }
  for (size_t b = 0; b < spec.bones.size(); ++b)
    if (outgoing[size_t(spec.bones[b].child)] == 0) name_of[size_t(spec.bones[b].child)] = bone_node[b] + "_EndSite";
  const std::vector<double> pos = bvh_world_positions(bvh);
  double worst = 0;
  for (int64_t f = 0; f < take.frames; ++f)
    for (size_t b = 0; b < spec.bones.size(); ++b) {
      const Bone& bone = spec.bones[b];
      const float* v = take.dirs.data() + (size_t(f) * spec.bones.size() + b) * 3;
      const glm::dvec3 expected(v[0], -v[1], -v[2]);  // TED Expressive → y up, facing +z
      const glm::dvec3 got = at(pos, bvh.joints.size(), f, bvh_joint(bvh, name_of[size_t(bone.child)])) -
                             at(pos, bvh.joints.size(), f, bvh_joint(bvh, name_of[size_t(bone.parent)]));
      worst = std::max(worst, test::degrees_between(expected, got));
    }
  EXPECT_LT(worst, 0.01);
}

// The character's BVH, read back, puts every joint where the retargeted pose
// puts it (centimetres).
void expect_bvh_matches_the_retargeted_pose(const GltfCharacter& ch, const BoundRetargetMap& map, const std::string& label) {
  const RetargetResult r = retarget(source_drivers(test::generated_take()), ch.skeleton, map);
  const Bvh bvh = parse_bvh(encode_character_bvh(ch.skeleton, r, map.metres_per_unit), label);
  ASSERT_EQ(bvh.frames, r.frames);
  const std::vector<double> pos = bvh_world_positions(bvh);
  double worst = 0;
  for (int64_t f = 0; f < r.frames; ++f) {
    const std::vector<glm::dvec3> expected = test::world_positions(ch.skeleton, r, f);
    for (int j = 0; j < ch.skeleton.joint_count(); ++j)
      worst = std::max(worst, glm::length(at(pos, bvh.joints.size(), f, bvh_joint(bvh, ch.skeleton.joints[size_t(j)].name)) -
                                          100.0 * expected[size_t(j)]));
  }
  EXPECT_LT(worst, 0.01) << label << ": worst joint position error, cm";
}

TEST(BvhExport, MannequinSkeletonMatchesTheRetargetedPose) {
  const GltfCharacter ch = default_character();
  expect_bvh_matches_the_retargeted_pose(
      ch, bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, "mannequin"), "mannequin");
}

TEST(BvhExport, ThirdPartyCharacterSkeletonsMatchTheRetargetedPose) {
  C2G2_ASSETS_OR_SKIP(assets);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(assets + "/characters/" + c.name + "/" + c.file);
    expect_bvh_matches_the_retargeted_pose(
        ch, bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name), c.name);
  }
}

}  // namespace
}  // namespace c2g2
