#include "character/character_skeleton.h"

#include "core/error.h"

namespace c2g2 {

std::optional<int> CharacterSkeleton::find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::vector<std::string> CharacterSkeleton::names() const {
  std::vector<std::string> out;
  for (const CharacterJoint& j : joints) out.push_back(j.name);
  return out;
}

void CharacterSkeleton::validate(const std::string& label) const {
  if (joints.empty()) fail(ErrorCode::kInvalidArgument, label + ": the skeleton has no joints");
  if (!(root_parent_scale > 0)) fail(ErrorCode::kInvalidArgument, label + ": the node above the skeleton has a scale that is not positive");
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].parent >= static_cast<int>(i))
      fail(ErrorCode::kInvalidArgument, label + ": joint '" + joints[i].name + "' comes before its parent");
    if (!(joints[i].scale > 0))
      fail(ErrorCode::kInvalidArgument, label + ": joint '" + joints[i].name + "' has a scale that is not positive");
  }
}

void CharacterSkeleton::forward_kinematics(const std::vector<glm::dquat>& local_rotations,
                                           std::vector<glm::dquat>& world_rotations,
                                           std::vector<glm::dvec3>& world_positions,
                                           const std::vector<glm::dvec3>* root_translations) const {
  const size_t n = joints.size();
  world_rotations.resize(n);
  world_positions.resize(n);
  std::vector<double> scales(n);
  for (size_t i = 0; i < n; ++i) {
    const CharacterJoint& j = joints[i];
    glm::dvec3 t = j.translation;
    if (j.parent < 0 && root_translations) t = (*root_translations)[i];
    glm::dquat parent_rotation = root_parent_rotation;
    glm::dvec3 parent_position = root_parent_translation;
    double parent_scale = root_parent_scale;
    if (j.parent >= 0) {
      const size_t p = static_cast<size_t>(j.parent);
      parent_rotation = world_rotations[p];
      parent_position = world_positions[p];
      parent_scale = scales[p];
    }
    world_positions[i] = parent_position + parent_rotation * (parent_scale * t);
    world_rotations[i] = glm::normalize(parent_rotation * local_rotations[i]);
    scales[i] = parent_scale * j.scale;
  }
}

std::vector<glm::dquat> CharacterSkeleton::rest_rotations() const {
  std::vector<glm::dquat> out;
  for (const CharacterJoint& j : joints) out.push_back(j.rotation);
  return out;
}

void CharacterSkeleton::rest_pose(std::vector<glm::dquat>& world_rotations,
                                  std::vector<glm::dvec3>& world_positions) const {
  forward_kinematics(rest_rotations(), world_rotations, world_positions);
}

double CharacterSkeleton::world_scale(int joint) const {
  double s = root_parent_scale;
  for (int j = joint; j >= 0; j = joints[static_cast<size_t>(j)].parent) s *= joints[static_cast<size_t>(j)].scale;
  return s;
}

}  // namespace c2g2
