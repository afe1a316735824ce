// Retargeting a generated take onto the real characters of
// ../shared/assets/characters (SOURCE.md there describes each file).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "gltf/gltf_character.h"
#include "plugin_test_support.h"
#include "retarget/retarget_presets.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

std::string character_path(const std::string& assets, const test::TestCharacter& c) {
  return assets + "/characters/" + c.name + "/" + c.file;
}

TEST(RetargetCharacters, SkeletonsLoadInMetresWithTheirQuirks) {
  C2G2_ASSETS_OR_SKIP(assets);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(character_path(assets, c));
    EXPECT_TRUE(ch.skinned) << c.name;
    const BoundRetargetMap map = bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name);
    std::vector<glm::dquat> rot;
    std::vector<glm::dvec3> pos;
    ch.skeleton.rest_pose(rot, pos);
    // SOURCE.md: hips / pelvis at about 1 m, heads 1.4–1.6 m, y up, facing +z.
    EXPECT_NEAR(pos[size_t(map[B::kHips])].y, 1.0, 0.1) << c.name;
    EXPECT_NEAR(pos[size_t(map[B::kHead])].y, 1.5, 0.15) << c.name;
    EXPECT_NEAR(map.metres_per_unit, 1.0, 0.0) << c.name;
    EXPECT_GT(map.character_frame[1].y, 0.99) << c.name;
    EXPECT_GT(map.character_frame[2].z, 0.99) << c.name;
    // Left is the character's left: +x when facing +z.
    EXPECT_GT(pos[size_t(map[B::kLeftHand])].x, 0.4) << c.name;
  }
  // Michelle's armature node carries 0.01 (centimetre joints, metre scene).
  const GltfCharacter michelle = read_gltf_character(character_path(assets, test::test_characters()[0]));
  EXPECT_NEAR(michelle.skeleton.root_parent_scale, 0.01, 1e-6);
  EXPECT_EQ(michelle.clips.size(), 2u);
}

TEST(RetargetCharacters, AutoDetectionFindsWhatThePresetsName) {
  C2G2_ASSETS_OR_SKIP(assets);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(character_path(assets, c));
    const BoundRetargetMap preset = bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name);
    const BoundRetargetMap detected = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, c.name);
    int compared = 0;
    for (int b = 0; b < kHumanoidBoneCount; ++b) {
      if (preset.joint[size_t(b)] < 0) continue;
      ++compared;
      EXPECT_EQ(detected.joint[size_t(b)], preset.joint[size_t(b)]) << c.name << " " << humanoid_bone_name(static_cast<B>(b));
    }
    // Torso, neck, head, arms, 30 finger joints and legs.
    EXPECT_GE(compared, 52) << c.name;
    EXPECT_FALSE(detected.report.text().empty());
  }
}

TEST(RetargetCharacters, EveryMappedBoneFollowsTheGeneratedDirectionWithin3Degrees) {
  C2G2_ASSETS_OR_SKIP(assets);
  const Motion& take = test::generated_take();
  ASSERT_GT(take.frames, 30);
  const SourceDrivers drivers = source_drivers(take);
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(character_path(assets, c));
    for (bool use_preset : {true, false}) {
      const RetargetMap m = use_preset ? retarget_preset(c.preset) : detect_retarget_map(ch.skeleton);
      const BoundRetargetMap map = bind_retarget_map(m, ch.skeleton, &ch.document.json, c.name);
      // Directions as copied: the proportion fit turns the superhero's short
      // arms on purpose (test_proportion_fit.cpp) and leaves the others as they are.
      RetargetOptions copied;
      copied.proportions = ProportionMode::kOff;
      const RetargetResult r = retarget(drivers, ch.skeleton, map, copied);
      const test::DirectionCheck check = test::check_directions(take, ch.skeleton, map, r);
      // Spine, 2 × (clavicle, upper arm, forearm, hand, 10 finger segments), head.
      EXPECT_EQ(check.segments, 30) << c.name;
      EXPECT_LE(check.worst_degrees, 3.0) << c.name << " (" << m.name << "): worst at " << check.worst_what;
      // The check itself: the rest pose is far from the generated one.
      RetargetOptions rest;
      rest.weight = 0.0;
      EXPECT_GT(test::check_directions(take, ch.skeleton, map, retarget(drivers, ch.skeleton, map, rest)).worst_degrees, 20.0);
      std::printf("[ %s / %s ] worst bone direction error %.4f deg (%s), %lld frames\n", c.name, m.name.c_str(),
                  check.worst_degrees, check.worst_what.c_str(), static_cast<long long>(take.frames));
    }
  }
}

TEST(RetargetCharacters, RotationsAreUnitAndContinuousWithoutFlips) {
  C2G2_ASSETS_OR_SKIP(assets);
  const Motion& take = test::generated_take();
  const SourceDrivers drivers = source_drivers(take);
  // The largest frame-to-frame turn of any generated bone bounds how far a
  // joint that aims it may turn, plus the twist it takes from the palm or face.
  double source_step = 0;
  for (int64_t f = 1; f < drivers.frames; ++f)
    for (int d = 0; d < kDriverCount; ++d)
      if (drivers.present[size_t(d)])
        source_step = std::max(source_step, test::degrees_between(drivers.at(f, Driver(d)), drivers.at(f - 1, Driver(d))));
  for (const auto& c : test::test_characters()) {
    const GltfCharacter ch = read_gltf_character(character_path(assets, c));
    const BoundRetargetMap map = bind_retarget_map(retarget_preset(c.preset), ch.skeleton, &ch.document.json, c.name);
    const RetargetResult r = retarget(drivers, ch.skeleton, map);
    double worst_step = 0;
    for (int64_t f = 0; f < r.frames; ++f)
      for (int j = 0; j < r.joints; ++j) {
        const glm::dquat& q = r.rotation(f, j);
        ASSERT_NEAR(glm::length(q), 1.0, 1e-9);
        if (f == 0) continue;
        const double dot = glm::dot(q, r.rotation(f - 1, j));
        ASSERT_GE(dot, 0.0) << c.name << " joint " << ch.skeleton.joints[size_t(j)].name << " frame " << f;
        worst_step = std::max(worst_step, 2 * std::acos(std::min(1.0, dot)) * 180 / M_PI);
      }
    EXPECT_LE(worst_step, 2 * source_step + 10) << c.name;
    std::printf("[ %s ] largest joint turn between frames %.1f deg (largest bone turn %.1f deg)\n", c.name, worst_step,
                source_step);
  }
}

}  // namespace
}  // namespace c2g2
