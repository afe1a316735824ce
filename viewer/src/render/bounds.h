// An axis-aligned box in world space (metres, y up), for framing the camera
// and placing the stick figure.
#ifndef C2G2_VIEWER_RENDER_BOUNDS_H
#define C2G2_VIEWER_RENDER_BOUNDS_H

#include <glm/vec3.hpp>

namespace c2g2::viewer {

struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void extend(const glm::vec3& point);
  void extend(const Bounds& other);
  glm::vec3 centre() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
  // Radius of the sphere through the corners.
  float radius() const;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_BOUNDS_H
