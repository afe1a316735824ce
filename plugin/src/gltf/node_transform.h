// A glTF node's local transform as translation, rotation and scale, from its
// TRS fields or its matrix (decomposed; glTF forbids shear there).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace c2g2 {

struct NodeTransform {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1, 0, 0, 0};
  glm::dvec3 scale{1.0};  // negative x when the matrix mirrors

  glm::dmat4 matrix() const;
};

NodeTransform decompose(const glm::dmat4& m);
// Throws kParse naming `label` when the fields are malformed.
NodeTransform node_transform(const nlohmann::ordered_json& node, const std::string& label);

}  // namespace c2g2
