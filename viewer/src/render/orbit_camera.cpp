#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace c2g2::viewer {

namespace {

constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};

// Unit vector from the target towards the eye.
glm::vec3 view_direction(const OrbitCamera& camera) {
  const float yaw = glm::radians(camera.yaw_degrees);
  const float pitch = glm::radians(camera.pitch_degrees);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

float clamp_distance(float distance) {
  if (!std::isfinite(distance)) return OrbitCamera::kMaxDistance;
  return std::clamp(distance, OrbitCamera::kMinDistance, OrbitCamera::kMaxDistance);
}

}  // namespace

glm::vec3 OrbitCamera::eye() const { return target + view_direction(*this) * distance; }

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, kUp); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float safe_aspect = (std::isfinite(aspect) && aspect > 0.0f) ? aspect : 1.0f;
  // Near and far follow the distance so depth precision suits any scale.
  return glm::perspective(glm::radians(vertical_fov_degrees), safe_aspect, distance * 0.01f, distance * 100.0f);
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
  if (bounds.empty()) return;
  target = bounds.centre();
  const float radius = std::max(bounds.radius(), 1e-3f);
  const float half_vertical = glm::radians(vertical_fov_degrees) * 0.5f;
  const float safe_aspect = (std::isfinite(aspect) && aspect > 0.0f) ? aspect : 1.0f;
  const float half_horizontal = std::atan(std::tan(half_vertical) * safe_aspect);
  distance = clamp_distance(radius / std::sin(std::min(half_vertical, half_horizontal)));
}

void OrbitCamera::orbit(float yaw_delta_degrees, float pitch_delta_degrees) {
  yaw_degrees = std::fmod(yaw_degrees + yaw_delta_degrees, 360.0f);
  pitch_degrees = std::clamp(pitch_degrees + pitch_delta_degrees, -kMaxPitchDegrees, kMaxPitchDegrees);
}

void OrbitCamera::zoom(float factor) {
  if (std::isfinite(factor) && factor > 0.0f) distance = clamp_distance(distance * factor);
}

void OrbitCamera::pan(float right, float up) {
  const glm::vec3 forward = -view_direction(*this);
  const glm::vec3 right_axis = glm::normalize(glm::cross(forward, kUp));
  const glm::vec3 up_axis = glm::cross(right_axis, forward);
  target += (right_axis * right + up_axis * up) * distance;
}

}  // namespace c2g2::viewer
