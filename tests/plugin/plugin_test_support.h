// Shared by the plugin tests: a generated take, the third-party characters
// of ../shared/assets/characters, and independent measurements of a
// retargeted pose (forward kinematics and TED directions computed here, not
// through the code under test).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "motion/motion.h"
#include "retarget/map_detection.h"
#include "retarget/retargeter.h"

namespace c2g2::test {

// A synthetic take on the TED Expressive skeleton (procedural gestures to
// espeak-ng speech, docs/synthetic_corpus.md), unit vectors, 15 fps; made once.
const Motion& generated_take();
// The same take in real length (the speaker's bone lengths).
const Motion& generated_take_real_length();

struct TestCharacter {
  const char* name;    // folder under characters/
  const char* file;    // inside it
  const char* preset;  // the preset that fits it
};
const std::vector<TestCharacter>& test_characters();

double degrees_between(const glm::dvec3& a, const glm::dvec3& b);
// The angle of the rotation from one orientation to the other.
double degrees_between(const glm::dquat& a, const glm::dquat& b);

// Joint `name` of a TED Expressive frame (`joints` from joint_positions()) in
// the canonical character frame: x left, y up, z forward, i.e. (x, −y, −z).
glm::dvec3 ted_joint(const Motion& motion, const std::vector<float>& joints, int64_t frame, const std::string& name);

// World positions of one frame of a result, by the test's own FK.
std::vector<glm::dvec3> world_positions(const CharacterSkeleton& skeleton, const RetargetResult& result, int64_t frame,
                                        std::vector<glm::dquat>* world_rotations = nullptr);

struct DirectionCheck {
  double worst_degrees = 0.0;
  int segments = 0;        // bone segments compared per frame
  std::string worst_what;  // "leftUpperArm frame 12"
};
// Every mapped bone segment of the retargeted result against the motion's
// directions (TED Expressive axes turned into the character frame), plus the
// head's forward direction relative to the mean pose, at every frame.
DirectionCheck check_directions(const Motion& motion, const CharacterSkeleton& skeleton, const BoundRetargetMap& map,
                                const RetargetResult& result);

}  // namespace c2g2::test
