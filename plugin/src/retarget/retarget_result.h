// A retargeted take on a character skeleton: per frame, every joint's local
// rotation and translation, and which joints the take animates. The solver
// (retargeter.h) makes it; glTF / BVH export, previews and the C ABI's clips
// read it without depending on the solver.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace c2g2 {

struct RetargetResult {
  int64_t frames = 0;
  double fps = 15.0;
  int joints = 0;
  std::vector<glm::dquat> rotations;     // frames × joints, local
  std::vector<glm::dvec3> translations;  // frames × joints, local (rest or base clip)
  std::vector<char> rotation_animated;     // per joint
  std::vector<char> translation_animated;  // per joint (base-clip channels)

  const glm::dquat& rotation(int64_t frame, int joint) const { return rotations[size_t(frame) * size_t(joints) + size_t(joint)]; }
  const glm::dvec3& translation(int64_t frame, int joint) const {
    return translations[size_t(frame) * size_t(joints) + size_t(joint)];
  }
};

}  // namespace c2g2
