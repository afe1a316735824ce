// A camera that circles a target point: what the viewport's mouse controls
// change (drag to orbit, wheel to zoom, shift-drag to pan).
#ifndef C2G2_VIEWER_RENDER_ORBIT_CAMERA_H
#define C2G2_VIEWER_RENDER_ORBIT_CAMERA_H

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/bounds.h"

namespace c2g2::viewer {

struct OrbitCamera {
  static constexpr float kMaxPitchDegrees = 89.0f;
  static constexpr float kMinDistance = 0.01f;
  static constexpr float kMaxDistance = 1.0e4f;

  // 0: looking at the front of a character that faces +z (the glTF
  // convention), from +z; positive turns the camera to the character's left.
  float yaw_degrees = 0.0f;
  // Positive looks down from above.
  float pitch_degrees = 10.0f;
  float distance = 3.0f;  // from the target, world units
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  float vertical_fov_degrees = 35.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  // `aspect` = width / height of the viewport.
  glm::mat4 projection(float aspect) const;

  // Aims at the centre of `bounds` and moves back until its bounding sphere
  // fits the view (yaw and pitch are kept). Empty bounds change nothing.
  void frame(const Bounds& bounds, float aspect);
  // Mouse controls: degrees to turn, a distance factor (< 1 zooms in), and a
  // shift of the target in units of the distance along the view's axes.
  void orbit(float yaw_delta_degrees, float pitch_delta_degrees);
  void zoom(float factor);
  void pan(float right, float up);
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_ORBIT_CAMERA_H
