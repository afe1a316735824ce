#include "render/bounds.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace c2g2::viewer {

void Bounds::extend(const glm::vec3& point) {
  min = glm::min(min, point);
  max = glm::max(max, point);
}

void Bounds::extend(const Bounds& other) {
  if (other.empty()) return;
  extend(other.min);
  extend(other.max);
}

float Bounds::radius() const { return empty() ? 0.0f : 0.5f * glm::length(size()); }

}  // namespace c2g2::viewer
