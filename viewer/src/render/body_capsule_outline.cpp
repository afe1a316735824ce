#include "render/body_capsule_outline.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

namespace c2g2::viewer {
namespace {

constexpr int kRingPoints = 16;

// Two unit vectors across `axis`.
void across(const glm::vec3& axis, glm::vec3& u, glm::vec3& v) {
  const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  u = glm::normalize(glm::cross(axis, helper));
  v = glm::cross(axis, u);
}

void add_line(StickFigureFrame& out, const std::vector<glm::vec3>& points) {
  const int first = static_cast<int>(out.positions.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.positions.push_back(points[i]);
    out.parents.push_back(i == 0 ? -1 : first + static_cast<int>(i) - 1);
  }
}

}  // namespace

StickFigureFrame body_capsule_outlines(const std::vector<BodyCapsuleShape>& capsules,
                                       const std::vector<glm::mat4>& rest_world,
                                       const std::vector<glm::mat4>& posed_world) {
  StickFigureFrame out;
  for (const BodyCapsuleShape& c : capsules) {
    if (c.node < 0 || static_cast<std::size_t>(c.node) >= rest_world.size() ||
        static_cast<std::size_t>(c.node) >= posed_world.size())
      continue;
    const glm::mat4 move = posed_world[static_cast<std::size_t>(c.node)] * glm::inverse(rest_world[static_cast<std::size_t>(c.node)]);
    const glm::vec3 a = glm::vec3(move * glm::vec4(c.a, 1.0f)), b = glm::vec3(move * glm::vec4(c.b, 1.0f));
    const glm::vec3 along = b - a;
    const glm::vec3 axis = glm::length(along) > 1e-6f ? glm::normalize(along) : glm::vec3(0, 1, 0);
    glm::vec3 u, v;
    across(axis, u, v);
    for (const glm::vec3& centre : {a, b}) {
      std::vector<glm::vec3> ring;
      for (int k = 0; k <= kRingPoints; ++k) {
        const float t = 6.2831853f * static_cast<float>(k) / kRingPoints;
        ring.push_back(centre + c.radius * (std::cos(t) * u + std::sin(t) * v));
      }
      add_line(out, ring);
    }
    for (const glm::vec3& side : {u, v, -u, -v}) add_line(out, {a + c.radius * side, b + c.radius * side});
  }
  return out;
}

}  // namespace c2g2::viewer
