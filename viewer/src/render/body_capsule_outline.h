// The body's capsules (c2g2_character_body_capsules: what retargeting keeps
// the hands out of) as outlines to draw over the character: per capsule a
// ring around each end and four lines along its sides, moved with its joint.
#ifndef C2G2_VIEWER_RENDER_BODY_CAPSULE_OUTLINE_H
#define C2G2_VIEWER_RENDER_BODY_CAPSULE_OUTLINE_H

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/stick_figure.h"

namespace c2g2::viewer {

struct BodyCapsuleShape {
  int node = -1;         // the model node of the joint it rides on
  glm::vec3 a{0.0f}, b{0.0f};  // the segment's ends in the rest pose, scene units
  float radius = 0.0f;
};

// Polylines (each point's parent is the point before it on its line) of
// every capsule posed by `posed_world` against `rest_world` (node world
// matrices of the same model).
StickFigureFrame body_capsule_outlines(const std::vector<BodyCapsuleShape>& capsules,
                                       const std::vector<glm::mat4>& rest_world,
                                       const std::vector<glm::mat4>& posed_world);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_BODY_CAPSULE_OUTLINE_H
