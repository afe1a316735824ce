#include "motion/rotations.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace c2g2 {
namespace {

// Rodrigues' formula for a unit axis.
glm::dmat3 rodrigues(const glm::dvec3& axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // glm is column-major: m[column][row].
  glm::dmat3 m;
  m[0] = {t * x * x + c, t * x * y + s * z, t * x * z - s * y};
  m[1] = {t * x * y - s * z, t * y * y + c, t * y * z + s * x};
  m[2] = {t * x * z + s * y, t * y * z - s * x, t * z * z + c};
  return m;
}

}  // namespace

glm::dmat3 axis_rotation(int axis, double radians) {
  glm::dvec3 a(0.0);
  a[axis] = 1.0;
  return rodrigues(a, radians);
}

glm::dmat3 axis_angle_rotation(const glm::dvec3& v) {
  const double angle = glm::length(v);
  if (angle < 1e-12) return glm::dmat3(1.0);
  return rodrigues(v / angle, angle);
}

glm::dmat3 rotation_between(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 axis = glm::cross(from, to);
  const double s = glm::length(axis);
  const double c = glm::dot(from, to);
  if (s > 1e-12) return rodrigues(axis / s, std::atan2(s, c));
  if (c > 0) return glm::dmat3(1.0);
  // Opposite vectors: half a turn about any axis perpendicular to them.
  const glm::dvec3 helper = std::abs(from.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return rodrigues(glm::normalize(glm::cross(from, helper)), M_PI);
}

}  // namespace c2g2
