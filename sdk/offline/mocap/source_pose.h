// What every importer hands to the joint map: the source skeleton's joints
// and, one frame at a time, each joint's world position and orientation in
// the source's own units and axes.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

struct SourceSkeleton {
  std::vector<std::string> joint_names;  // unique; index = joint id
  std::vector<int> parents;              // -1 for a root; parents come first

  std::optional<int> find(const std::string& name) const {
    for (size_t i = 0; i < joint_names.size(); ++i)
      if (joint_names[i] == name) return static_cast<int>(i);
    return std::nullopt;
  }
};

struct SourcePose {
  std::vector<glm::dvec3> positions;  // world, source units
  // World orientation of each joint's local frame: a point fixed to the joint
  // at local offset o lies at positions[j] + rotations[j] * o.
  std::vector<glm::dmat3> rotations;
};

}  // namespace c2g2
