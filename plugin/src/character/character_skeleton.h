// A target character's skeleton as the retargeter sees it: joints with names,
// parents and rest (bind) transforms, plus the fixed transform above the
// root. Joints are stored parents-first, so one pass does forward kinematics.
//
// Scales: a joint and everything above it may carry a uniform scale (FBX
// imports put 0.01 on an armature node); rotations then compose as plain
// rotations and positions scale. Non-uniform or negative scales above an
// animated joint make "rotate this bone to that direction" ill-defined and
// are refused when the skeleton is built (see validate()).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

struct CharacterJoint {
  std::string name;
  int parent = -1;  // index into CharacterSkeleton::joints; -1 for a root
  int node = -1;    // glTF node index (-1 for skeletons made by code)
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1, 0, 0, 0};
  double scale = 1.0;  // uniform
};

struct CharacterSkeleton {
  std::vector<CharacterJoint> joints;  // parents first
  // World transform of the node above each root joint (identity when the
  // joint is a scene root): its rotation and uniform scale.
  glm::dquat root_parent_rotation{1, 0, 0, 0};
  glm::dvec3 root_parent_translation{0.0};
  double root_parent_scale = 1.0;

  int joint_count() const { return static_cast<int>(joints.size()); }
  std::optional<int> find(const std::string& name) const;
  std::vector<std::string> names() const;
  // Throws kInvalidArgument "<label>: ..." when parents do not come first or a
  // scale is not positive.
  void validate(const std::string& label) const;

  // World rotations and positions for given local rotations (joint_count
  // entries) and an optional replacement of every root's translation.
  void forward_kinematics(const std::vector<glm::dquat>& local_rotations, std::vector<glm::dquat>& world_rotations,
                          std::vector<glm::dvec3>& world_positions,
                          const std::vector<glm::dvec3>* root_translations = nullptr) const;
  std::vector<glm::dquat> rest_rotations() const;
  // Rest-pose world positions and rotations.
  void rest_pose(std::vector<glm::dquat>& world_rotations, std::vector<glm::dvec3>& world_positions) const;
  // Accumulated uniform scale from the scene down to and including `joint`.
  double world_scale(int joint) const;
};

}  // namespace c2g2
