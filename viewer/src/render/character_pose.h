// Posing a CharacterModel: the character's per-joint local rotations and
// translations (as c2g2_clip_sample_pose gives them, in the c2g2 character's
// joint order) become node world matrices and skin joint matrices
// (world × inverse bind) for linear blend skinning.
#ifndef C2G2_VIEWER_RENDER_CHARACTER_POSE_H
#define C2G2_VIEWER_RENDER_CHARACTER_POSE_H

#include <cstddef>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/character_model.h"

namespace c2g2::viewer {

struct CharacterPose {
  std::vector<float> rotations;     // joints × 4: x, y, z, w (glTF order)
  std::vector<float> translations;  // joints × 3, or empty for the rest translations

  bool empty() const { return rotations.empty(); }
};

// Which node of the model each of the c2g2 character's joints drives. The SDK
// makes its joints from the same file with the same reader, so joint i is
// skeleton_nodes()[i] (gltf/gltf_hierarchy.h); the names
// (c2g2_character_joint_name) only confirm that the two belong together.
class PoseBinding {
 public:
  PoseBinding() = default;
  // Throws std::runtime_error naming the model and the first joint whose
  // name differs, or both joint counts.
  PoseBinding(const CharacterModel& model, const std::vector<std::string>& joint_names);

  std::size_t joint_count() const { return nodes_.size(); }
  int node_of_joint(std::size_t joint) const { return nodes_.at(joint); }

 private:
  std::vector<int> nodes_;
};

// World matrix of every node in the rest pose.
std::vector<glm::mat4> rest_node_world_matrices(const CharacterModel& model);

// World matrix of every node with the pose applied to the bound joints (their
// rest scale is kept). An empty pose gives the rest pose. Throws
// std::runtime_error when the pose's sizes do not match the binding or a
// value is not finite.
std::vector<glm::mat4> posed_node_world_matrices(const CharacterModel& model, const PoseBinding& binding,
                                                 const CharacterPose& pose);

// One matrix per skin joint: joint node world × inverse bind matrix.
std::vector<glm::mat4> skin_joint_matrices(const CharacterModel& model, const std::vector<glm::mat4>& node_world);

// Where linear blend skinning puts a vertex (the GPU does the same).
glm::vec3 skin_position(const GltfVertex& vertex, const std::vector<glm::mat4>& joint_matrices);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_CHARACTER_POSE_H
