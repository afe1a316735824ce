#include "render/character_pose.h"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace c2g2::viewer {

namespace {

glm::mat4 compose(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale) {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::mat4(1.0f), scale);
}

std::vector<glm::mat4> world_from_locals(const CharacterModel& model, const std::vector<glm::mat4>& locals) {
  std::vector<glm::mat4> world(locals.size());
  for (int node : model.nodes_parents_first()) {
    const int parent = model.nodes()[node].parent;
    world[node] = parent < 0 ? locals[node] : world[parent] * locals[node];
  }
  return world;
}

std::vector<glm::mat4> rest_locals(const CharacterModel& model) {
  std::vector<glm::mat4> locals;
  locals.reserve(model.nodes().size());
  for (const GltfNode& node : model.nodes()) locals.push_back(glm::mat4(node.rest.matrix()));
  return locals;
}

bool finite(const float* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace

PoseBinding::PoseBinding(const CharacterModel& model, const std::vector<std::string>& joint_names)
    : nodes_(skeleton_nodes(model.hierarchy())) {
  for (std::size_t joint = 0; joint < joint_names.size() && joint < nodes_.size(); ++joint) {
    const std::string name = joint_name(model.hierarchy(), nodes_[joint]);
    if (name != joint_names[joint]) {
      throw std::runtime_error(model.label() + ": joint " + std::to_string(joint) + " of the character's skeleton is '" +
                               joint_names[joint] + "', but the file's is '" + name + "'");
    }
  }
  if (joint_names.size() != nodes_.size()) {
    throw std::runtime_error(model.label() + ": the character's skeleton has " + std::to_string(joint_names.size()) +
                             " joints, the file's " + std::to_string(nodes_.size()));
  }
}

std::vector<glm::mat4> rest_node_world_matrices(const CharacterModel& model) {
  return world_from_locals(model, rest_locals(model));
}

std::vector<glm::mat4> posed_node_world_matrices(const CharacterModel& model, const PoseBinding& binding,
                                                 const CharacterPose& pose) {
  std::vector<glm::mat4> locals = rest_locals(model);
  if (pose.empty()) return world_from_locals(model, locals);
  const std::size_t joints = binding.joint_count();
  if (pose.rotations.size() != joints * 4) {
    throw std::runtime_error(model.label() + ": the pose has " + std::to_string(pose.rotations.size()) +
                             " rotation floats, the character's " + std::to_string(joints) + " joints need " +
                             std::to_string(joints * 4));
  }
  if (!pose.translations.empty() && pose.translations.size() != joints * 3) {
    throw std::runtime_error(model.label() + ": the pose has " + std::to_string(pose.translations.size()) +
                             " translation floats, the character's " + std::to_string(joints) + " joints need " +
                             std::to_string(joints * 3));
  }
  for (std::size_t joint = 0; joint < joints; ++joint) {
    const int node_index = binding.node_of_joint(joint);
    const GltfNode& node = model.nodes()[node_index];
    const float* q = &pose.rotations[joint * 4];
    if (!finite(q, 4)) throw std::runtime_error(model.label() + ": the pose's rotation of '" + node.name + "' is not finite");
    glm::quat rotation(q[3], q[0], q[1], q[2]);
    const float length = glm::length(rotation);
    if (length < 1e-6f) throw std::runtime_error(model.label() + ": the pose's rotation of '" + node.name + "' is zero");
    rotation /= length;
    glm::vec3 translation(node.rest.translation);
    if (!pose.translations.empty()) {
      const float* t = &pose.translations[joint * 3];
      if (!finite(t, 3)) {
        throw std::runtime_error(model.label() + ": the pose's translation of '" + node.name + "' is not finite");
      }
      translation = glm::vec3(t[0], t[1], t[2]);
    }
    locals[node_index] = compose(translation, rotation, glm::vec3(node.rest.scale));
  }
  return world_from_locals(model, locals);
}

std::vector<glm::mat4> skin_joint_matrices(const CharacterModel& model, const std::vector<glm::mat4>& node_world) {
  const GltfMeshSkin& skin = model.skin();
  std::vector<glm::mat4> matrices(skin.joint_nodes.size());
  for (std::size_t joint = 0; joint < skin.joint_nodes.size(); ++joint) {
    matrices[joint] = node_world.at(skin.joint_nodes[joint]) * skin.inverse_bind_matrices[joint];
  }
  return matrices;
}

glm::vec3 skin_position(const GltfVertex& vertex, const std::vector<glm::mat4>& joint_matrices) {
  glm::mat4 blended(0.0f);
  for (int i = 0; i < 4; ++i) blended += joint_matrices.at(vertex.joints[i]) * vertex.weights[i];
  return glm::vec3(blended * glm::vec4(vertex.position, 1.0f));
}

}  // namespace c2g2::viewer
