#include "render/stick_figure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace c2g2::viewer {

glm::vec3 ted_to_viewer_axes(const std::string& skeleton, const glm::vec3& position) {
  // Expressive: +x left, +y down, +z back → flip y and z (180° about x).
  if (skeleton == "ted_expressive") return {position.x, -position.y, -position.z};
  // Gesture: +x right, +y down, +z forward → flip x and y (180° about z).
  if (skeleton == "ted_gesture") return {-position.x, -position.y, position.z};
  throw std::runtime_error("stick figure: unknown skeleton '" + skeleton + "' (expected ted_expressive or ted_gesture)");
}

StickFigureFrame StickFigureMotion::frame(std::int64_t frame_index) const {
  if (frame_count < 1 || joint_count < 1 ||
      positions.size() != static_cast<std::size_t>(frame_count) * static_cast<std::size_t>(joint_count) * 3 ||
      parents.size() != static_cast<std::size_t>(joint_count)) {
    throw std::runtime_error("stick figure: the motion has no joint positions for " + std::to_string(frame_count) +
                             " frames of " + std::to_string(joint_count) + " joints");
  }
  const std::int64_t clamped = std::clamp<std::int64_t>(frame_index, 0, frame_count - 1);
  StickFigureFrame result;
  result.parents = parents;
  result.positions.reserve(joint_count);
  const float* at = &positions[static_cast<std::size_t>(clamped) * joint_count * 3];
  for (int joint = 0; joint < joint_count; ++joint) {
    result.positions.push_back(ted_to_viewer_axes(skeleton, {at[joint * 3], at[joint * 3 + 1], at[joint * 3 + 2]}));
  }
  return result;
}

StickFigureFrame StickFigureMotion::frame_at_time(double time_s) const {
  const double frame_index = std::isfinite(time_s) && fps > 0.0 ? std::floor(time_s * fps + 0.5) : 0.0;
  return frame(static_cast<std::int64_t>(std::clamp(frame_index, 0.0, static_cast<double>(frame_count))));
}

StickFigurePlacement place_stick_figure(const StickFigureFrame& frame, const Bounds& character, StickFigureSite site) {
  if (frame.positions.size() < 2) throw std::runtime_error("stick figure: a frame needs at least 2 joints");
  Bounds body = character;
  if (body.empty()) {
    body.extend(glm::vec3(-0.25f, 0.0f, -0.15f));
    body.extend(glm::vec3(0.25f, kDefaultHumanHeight, 0.15f));
  }
  const float height = std::max(body.size().y, 1e-3f);
  const float trunk = glm::length(frame.positions[1] - frame.positions[0]);
  StickFigurePlacement placement;
  placement.scale = trunk > 1e-6f ? kTrunkPerHeight * height / trunk : 1.0f;
  const glm::vec3 centre = body.centre();
  glm::vec3 neck_site(centre.x, body.min.y + kNeckHeightPerHeight * height, centre.z);
  if (site == StickFigureSite::kBeside) neck_site.x = body.max.x + std::max(0.6f * height, body.size().x) * 0.5f;
  placement.offset = neck_site - placement.scale * frame.positions[1];
  return placement;
}

Bounds placed_bounds(const StickFigureFrame& frame, const StickFigurePlacement& placement) {
  Bounds bounds;
  for (const glm::vec3& position : frame.positions) bounds.extend(placement.apply(position));
  return bounds;
}

}  // namespace c2g2::viewer
