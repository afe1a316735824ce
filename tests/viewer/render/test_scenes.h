// Fixed inputs of the render tests: a hand-written TED Expressive pose (no
// model, so the goldens do not move when the model is retrained), the
// built-in mannequin wearing it, and the pose's stick figure.
#ifndef C2G2_TESTS_VIEWER_RENDER_TEST_SCENES_H
#define C2G2_TESTS_VIEWER_RENDER_TEST_SCENES_H

#include <c2g2/c2g2.h>
#include <c2g2/c2g2_plugin.h>

#include <memory>
#include <string>
#include <vector>

#include "render/character_model.h"
#include "render/character_pose.h"
#include "render/stick_figure.h"

namespace c2g2::viewer::testing {

// Deleters so SDK handles clean up in tests that fail half-way.
struct SdkDeleter {
  void operator()(c2g2_motion* motion) const { c2g2_motion_destroy(motion); }
  void operator()(c2g2_character* character) const { c2g2_character_destroy(character); }
  void operator()(c2g2_clip* clip) const { c2g2_clip_destroy(clip); }
};
using MotionHandle = std::unique_ptr<c2g2_motion, SdkDeleter>;
using CharacterHandle = std::unique_ptr<c2g2_character, SdkDeleter>;
using ClipHandle = std::unique_ptr<c2g2_clip, SdkDeleter>;

enum class TestPose {
  kLeftForearmRaised,  // left forearm forward and up, right arm hanging, head up a little
  kBothArmsOut,        // both arms out to the sides and a little down
};

// 42 bone directions (TED Expressive, unit representation) of `pose`.
std::vector<float> ted_expressive_directions(TestPose pose);
// A one-frame unit motion of `pose` (throws with the SDK's message).
MotionHandle make_test_motion(TestPose pose);

// A character (with its SDK handle) posed by a retargeted motion.
struct PosedCharacter {
  CharacterHandle character;
  ClipHandle clip;
  std::shared_ptr<const CharacterModel> model;
  std::vector<std::string> joint_names;
  CharacterPose pose;
};

// The built-in mannequin wearing `motion` (its mesh from c2g2_clip_encode_glb).
PosedCharacter make_posed_mannequin(const c2g2_motion* motion);
// A glTF character file wearing `motion` (its mesh read from the file).
PosedCharacter make_posed_character_file(const std::string& path, const c2g2_motion* motion);

// Frame 0 of `motion` as a stick figure.
StickFigureFrame test_stick_figure(const c2g2_motion* motion);

}  // namespace c2g2::viewer::testing

#endif  // C2G2_TESTS_VIEWER_RENDER_TEST_SCENES_H
