// Loading characters with the SDK's glTF reader and posing them on the CPU:
// the same matrices the GPU skins with.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "render/character_model.h"
#include "render/character_pose.h"
#include "render/sdk_sources.h"
#include "test_scenes.h"

namespace c2g2::viewer::testing {
namespace {

namespace fs = std::filesystem;

std::string load_error(const std::string& path) {
  try {
    CharacterModel::load_file(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

std::string glb_error(const std::vector<std::uint8_t>& bytes) {
  try {
    CharacterModel::load_glb(bytes.data(), bytes.size(), "test.glb");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

fs::path scratch_dir() {
  const fs::path dir = fs::path(C2G2_TEST_BINARY_DIR) / "character_model_test" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A minimal skinned triangle as .gltf text with an embedded buffer, so tests
// can break one field at a time.
std::string triangle_gltf(const std::string& position_accessor_extra = "", int joints_value = 0) {
  // 3 positions (36 bytes) + 3 JOINTS_0 u8×4 (12 bytes) + 3 WEIGHTS_0 float×4 (48 bytes) = 96 bytes.
  std::vector<std::uint8_t> buffer(96, 0);
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(buffer.data(), positions, sizeof positions);
  for (int v = 0; v < 3; ++v) buffer[36 + v * 4] = static_cast<std::uint8_t>(joints_value);
  const float weights[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  std::memcpy(buffer.data() + 48, weights, sizeof weights);
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string base64;
  for (std::size_t i = 0; i < buffer.size(); i += 3) {
    const std::uint32_t chunk = (buffer[i] << 16) | (buffer[i + 1] << 8) | buffer[i + 2];
    for (int k = 3; k >= 0; --k) base64 += alphabet[(chunk >> (6 * k)) & 63];
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
"nodes":[{"name":"root","children":[]},{"name":"body","mesh":0,"skin":0}],
"skins":[{"joints":[0]}],
"meshes":[{"name":"tri","primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]}],
"buffers":[{"byteLength":96,"uri":"data:application/octet-stream;base64,)" +
         base64 + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12},
{"buffer":0,"byteOffset":48,"byteLength":48}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3")" +
         position_accessor_extra + R"(,"min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"},
{"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"}]})";
}

TEST(CharacterModel, LoadsTheMannequinFromTheSdksGlb) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter mannequin = make_posed_mannequin(motion.get());
  const CharacterModel& model = *mannequin.model;
  EXPECT_EQ(model.skin().joint_nodes.size(), mannequin.joint_names.size());
  EXPECT_FALSE(model.primitives().empty());
  for (const GltfPrimitive& primitive : model.primitives()) EXPECT_TRUE(primitive.skinned);
  ASSERT_EQ(model.materials().size(), 3u);
  EXPECT_NEAR(model.materials()[1].base_colour_factor.b, 0.85f, 1e-4f);  // mannequin_left is blue
  const Bounds& bounds = model.rest_bounds();
  EXPECT_NEAR(bounds.size().y, 1.75f, 0.1f);  // the 1.75 m mannequin
  EXPECT_NEAR(bounds.min.y, 0.0f, 0.05f);      // standing on the ground
  EXPECT_GT(bounds.size().x, 1.5f);            // T-pose
  EXPECT_TRUE(model.notes().empty());
}

TEST(CharacterModel, RestPoseSkinsEveryVertexOntoItself) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter mannequin = make_posed_mannequin(motion.get());
  const CharacterModel& model = *mannequin.model;
  const std::vector<glm::mat4> joints = skin_joint_matrices(model, rest_node_world_matrices(model));
  for (const GltfPrimitive& primitive : model.primitives()) {
    for (std::size_t v = 0; v < primitive.vertices.size(); v += 17) {
      const glm::vec3 skinned = skin_position(primitive.vertices[v], joints);
      EXPECT_LT(glm::length(skinned - primitive.vertices[v].position), 1e-4f) << "vertex " << v;
    }
  }
}

TEST(CharacterModel, ThePoseMovesTheLeftHandInFrontAndTheRightHandDown) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter mannequin = make_posed_mannequin(motion.get());
  const CharacterModel& model = *mannequin.model;
  const PoseBinding binding(model, mannequin.joint_names);
  const std::vector<glm::mat4> rest = rest_node_world_matrices(model);
  const std::vector<glm::mat4> posed = posed_node_world_matrices(model, binding, mannequin.pose);
  const int left_hand = model.find_node("leftHand");
  const int right_hand = model.find_node("rightHand");
  ASSERT_GE(left_hand, 0);
  ASSERT_GE(right_hand, 0);
  const glm::vec3 left_rest(rest[left_hand][3]), left_posed(posed[left_hand][3]);
  const glm::vec3 right_rest(rest[right_hand][3]), right_posed(posed[right_hand][3]);
  // T-pose hands are out at the sides at shoulder height.
  EXPECT_GT(left_rest.x, 0.6f);
  EXPECT_LT(right_rest.x, -0.6f);
  // The left forearm points forward (+z) and a little up; the right arm hangs.
  EXPECT_GT(left_posed.z, 0.2f);
  EXPECT_LT(left_posed.x, 0.5f);
  EXPECT_LT(right_posed.y, right_rest.y - 0.4f);
  // Rotations keep bone lengths: the upper arm and the forearm are as long
  // as at rest, while the bent elbow brings the hand closer to the shoulder.
  const int left_upper_arm = model.find_node("leftUpperArm");
  const int left_lower_arm = model.find_node("leftLowerArm");
  auto distance = [](const std::vector<glm::mat4>& world, int a, int b) {
    return glm::length(glm::vec3(world[a][3]) - glm::vec3(world[b][3]));
  };
  EXPECT_NEAR(distance(posed, left_upper_arm, left_lower_arm), distance(rest, left_upper_arm, left_lower_arm), 1e-4f);
  EXPECT_NEAR(distance(posed, left_lower_arm, left_hand), distance(rest, left_lower_arm, left_hand), 1e-4f);
  EXPECT_LT(distance(posed, left_upper_arm, left_hand), distance(rest, left_upper_arm, left_hand) - 0.1f);
}

TEST(CharacterModel, PosesThatDoNotFitAreRefused) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter mannequin = make_posed_mannequin(motion.get());
  const CharacterModel& model = *mannequin.model;
  const PoseBinding binding(model, mannequin.joint_names);
  CharacterPose short_pose = mannequin.pose;
  short_pose.rotations.pop_back();
  EXPECT_THROW(posed_node_world_matrices(model, binding, short_pose), std::runtime_error);
  CharacterPose nan_pose = mannequin.pose;
  nan_pose.translations[5] = std::numeric_limits<float>::quiet_NaN();
  try {
    posed_node_world_matrices(model, binding, nan_pose);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("not finite"), std::string::npos) << error.what();
  }
  try {
    PoseBinding(model, {"hips", "tail"});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("'tail'"), std::string::npos) << error.what();
  }
}

TEST(CharacterModel, LoadsAMinimalSkinnedGltf) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "tri.gltf") << triangle_gltf();
  const CharacterModel model = CharacterModel::load_file((dir / "tri.gltf").string());
  ASSERT_EQ(model.primitives().size(), 1u);
  EXPECT_EQ(model.primitives()[0].indices.size(), 3u);
  // No NORMAL: computed from the triangle (+z for this winding).
  EXPECT_NEAR(model.primitives()[0].vertices[0].normal.z, 1.0f, 1e-5f);
  EXPECT_EQ(&model.material_of(model.primitives()[0]), &CharacterModel::default_material());
}

TEST(CharacterModel, BadFilesNameTheFileAndTheProblem) {
  const fs::path dir = scratch_dir();
  const std::string missing = (dir / "absent.glb").string();
  EXPECT_NE(load_error(missing).find(missing + ": cannot open"), std::string::npos) << load_error(missing);

  std::ofstream(dir / "model.obj") << "v 0 0 0";
  EXPECT_NE(load_error((dir / "model.obj").string()).find("model.obj: a glTF file must end in .glb or .gltf"),
            std::string::npos);

  std::ofstream(dir / "broken.gltf") << "{\"asset\": ";
  const std::string broken = load_error((dir / "broken.gltf").string());
  EXPECT_NE(broken.find("broken.gltf"), std::string::npos) << broken;

  // An accessor reading past its buffer view.
  std::ofstream(dir / "overrun.gltf") << triangle_gltf(",\"byteOffset\":24");
  const std::string overrun = load_error((dir / "overrun.gltf").string());
  EXPECT_NE(overrun.find("overrun.gltf"), std::string::npos) << overrun;
  EXPECT_NE(overrun.find("POSITION"), std::string::npos) << overrun;

  // A vertex weighted to a joint the skin does not have.
  std::ofstream(dir / "joint.gltf") << triangle_gltf("", 7);
  const std::string joint = load_error((dir / "joint.gltf").string());
  EXPECT_NE(joint.find("JOINTS_0"), std::string::npos) << joint;
  EXPECT_NE(joint.find("joint 7 of 1"), std::string::npos) << joint;
}

TEST(CharacterModel, BadGlbBytesAreRefused) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const PosedCharacter mannequin = make_posed_mannequin(motion.get());
  const std::vector<std::uint8_t> glb = encode_clip_glb(mannequin.clip.get());
  EXPECT_NE(glb_error({}).find("test.glb: not a GLB file"), std::string::npos) << glb_error({});
  const std::vector<std::uint8_t> truncated(glb.begin(), glb.begin() + glb.size() / 2);
  EXPECT_NE(glb_error(truncated).find("test.glb: GLB length field does not match"), std::string::npos)
      << glb_error(truncated);
  const std::vector<std::uint8_t> garbage(1000, 0x41);
  EXPECT_NE(glb_error(garbage).find("test.glb"), std::string::npos);
}

}  // namespace
}  // namespace c2g2::viewer::testing
