#include "test_scenes.h"

#include <cmath>
#include <stdexcept>

#include "render/sdk_sources.h"

namespace c2g2::viewer::testing {

namespace {

void check(c2g2_status status, const char* call) {
  if (status != C2G2_OK) throw std::runtime_error(std::string(call) + ": " + c2g2_last_error_message());
}

struct Direction {
  float x, y, z;
};

// TED Expressive axes: +x the figure's left, +y down, +z back.
void set_bone(std::vector<float>& dirs, int bone, Direction d) {
  const float length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  dirs[bone * 3 + 0] = d.x / length;
  dirs[bone * 3 + 1] = d.y / length;
  dirs[bone * 3 + 2] = d.z / length;
}

// Bones of the TED Expressive table (docs/formats/motion.md: bone_pairs):
// 0 spine-neck, 1-2 neck-shoulders, 3-4 left arm, 5-19 left fingers
// (wrist-index/middle/pinky/ring/thumb, three each), 20-21 right arm, 22-36
// right fingers, 37 neck-nose, 38-39 nose-eyes, 40-41 eyes-ears.
void set_hand(std::vector<float>& dirs, int first_finger_bone, Direction along) {
  for (int bone = first_finger_bone; bone < first_finger_bone + 15; ++bone) set_bone(dirs, bone, along);
}

}  // namespace

std::vector<float> ted_expressive_directions(TestPose pose) {
  std::vector<float> dirs(42 * 3, 0.0f);
  set_bone(dirs, 0, {0.0f, -1.0f, -0.1f});
  set_bone(dirs, 1, {1.0f, 0.0f, 0.0f});
  set_bone(dirs, 2, {-1.0f, 0.0f, 0.0f});
  if (pose == TestPose::kLeftForearmRaised) {
    set_bone(dirs, 3, {0.35f, 0.94f, 0.05f});
    set_bone(dirs, 4, {0.1f, -0.35f, -0.93f});
    set_hand(dirs, 5, {0.1f, -0.5f, -0.86f});
    set_bone(dirs, 20, {-0.2f, 0.98f, 0.0f});
    set_bone(dirs, 21, {-0.05f, 0.99f, -0.12f});
    set_hand(dirs, 22, {-0.05f, 0.99f, -0.12f});
  } else {
    set_bone(dirs, 3, {0.95f, 0.3f, 0.0f});
    set_bone(dirs, 4, {0.95f, 0.25f, -0.15f});
    set_hand(dirs, 5, {0.95f, 0.25f, -0.15f});
    set_bone(dirs, 20, {-0.95f, 0.3f, 0.0f});
    set_bone(dirs, 21, {-0.95f, 0.25f, -0.15f});
    set_hand(dirs, 22, {-0.95f, 0.25f, -0.15f});
  }
  set_bone(dirs, 37, {0.0f, -0.6f, -0.8f});
  set_bone(dirs, 38, {-0.6f, -0.6f, 0.5f});
  set_bone(dirs, 39, {0.6f, -0.6f, 0.5f});
  set_bone(dirs, 40, {-0.7f, 0.1f, 0.7f});
  set_bone(dirs, 41, {0.7f, 0.1f, 0.7f});
  return dirs;
}

MotionHandle make_test_motion(TestPose pose) {
  const std::vector<float> dirs = ted_expressive_directions(pose);
  c2g2_motion* motion = nullptr;
  check(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, 1, dirs.data(), dirs.size(), &motion),
        "c2g2_motion_create");
  return MotionHandle(motion);
}

namespace {

PosedCharacter wear(CharacterHandle character, const c2g2_motion* motion) {
  PosedCharacter result;
  result.character = std::move(character);
  c2g2_clip* clip = nullptr;
  check(c2g2_retarget(result.character.get(), nullptr, motion, nullptr, &clip), "c2g2_retarget");
  result.clip.reset(clip);
  result.joint_names = character_joint_names(result.character.get());
  result.pose = sample_clip_pose(result.clip.get(), 0.0);
  return result;
}

}  // namespace

PosedCharacter make_posed_mannequin(const c2g2_motion* motion) {
  c2g2_character* character = nullptr;
  check(c2g2_character_create_mannequin(1, &character), "c2g2_character_create_mannequin");
  PosedCharacter result = wear(CharacterHandle(character), motion);
  const std::vector<std::uint8_t> glb = encode_clip_glb(result.clip.get());
  result.model = std::make_shared<CharacterModel>(CharacterModel::load_glb(glb.data(), glb.size(), "mannequin.glb"));
  return result;
}

PosedCharacter make_posed_character_file(const std::string& path, const c2g2_motion* motion) {
  c2g2_character* character = nullptr;
  check(c2g2_character_load_file(path.c_str(), &character), "c2g2_character_load_file");
  PosedCharacter result = wear(CharacterHandle(character), motion);
  result.model = std::make_shared<CharacterModel>(CharacterModel::load_file(path));
  return result;
}

StickFigureFrame test_stick_figure(const c2g2_motion* motion) { return stick_figure_motion(motion).frame(0); }

}  // namespace c2g2::viewer::testing
