// Rotation matrices for forward kinematics (glm, column vectors: v' = R v).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace c2g2 {

// Right-handed rotation by `radians` about the x (0), y (1) or z (2) axis.
glm::dmat3 axis_rotation(int axis, double radians);
// Rotation by |v| radians about v (SMPL-X axis-angle); identity for v = 0.
glm::dmat3 axis_angle_rotation(const glm::dvec3& v);
// Smallest rotation that turns unit vector `from` onto unit vector `to`.
glm::dmat3 rotation_between(const glm::dvec3& from, const glm::dvec3& to);

}  // namespace c2g2
