// A real character with base-colour textures (Quaternius Superhero, CC0, in
// ../shared/assets): skipped when the assets are not there.
#include <gtest/gtest.h>

#include <filesystem>

#include "../viewer_test_data.h"
#include "render_golden_test.h"
#include "test_scenes.h"

namespace c2g2::viewer::testing {
namespace {

const std::string kSuperhero =
    shared_assets_dir() + "/characters/quaternius_superhero_male/Superhero_Male_FullBody.gltf";

class TexturedCharacter : public RenderGoldenTest {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kSuperhero)) GTEST_SKIP() << "assets not available: " << kSuperhero;
    RenderGoldenTest::SetUp();
  }
};

TEST(TexturedCharacterModel, LoadsItsBaseColourTextures) {
  if (!std::filesystem::exists(kSuperhero)) GTEST_SKIP() << "assets not available: " << kSuperhero;
  // The file also names normal and roughness maps that are not shipped:
  // only base colours are read, so they do not matter.
  const CharacterModel model = CharacterModel::load_file(kSuperhero);
  EXPECT_EQ(model.skin().joint_nodes.size(), 65u);
  EXPECT_EQ(model.primitives().size(), 3u);
  EXPECT_EQ(model.textures().size(), 3u);  // body, hair and eye base colours
  for (const CharacterTexture& texture : model.textures()) EXPECT_FALSE(texture.image.empty()) << texture.name;
  for (const GltfMaterial& material : model.materials()) EXPECT_GE(material.base_colour_texture, 0) << material.name;
  EXPECT_NEAR(model.rest_bounds().size().y, 1.75f, 0.2f);
  bool noted_missing_normal_map = false;
  for (const std::string& note : model.notes()) noted_missing_normal_map |= note.find("T_Superhero_Male_Normal.png") != std::string::npos;
  EXPECT_TRUE(noted_missing_normal_map);
}

TEST_F(TexturedCharacter, SuperheroInAPose) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter hero = make_posed_character_file(kSuperhero, motion.get());
  renderer_->set_character(hero.model, hero.joint_names);
  ViewportScene scene;
  scene.character_pose = hero.pose;
  frame_camera(scene);
  expect_matches_golden(render(scene), "superhero_posed");
}

}  // namespace
}  // namespace c2g2::viewer::testing
