// Everything one viewport frame shows: what the app fills in each frame and
// hands to ViewportRenderer::render.
#ifndef C2G2_VIEWER_RENDER_VIEWPORT_SCENE_H
#define C2G2_VIEWER_RENDER_VIEWPORT_SCENE_H

#include <glm/vec3.hpp>

#include "render/character_pose.h"
#include "render/orbit_camera.h"
#include "render/stick_figure.h"

namespace c2g2::viewer {

enum class ViewportLayout {
  kCharacter,    // the skinned character only
  kStickFigure,  // the generated TED skeleton only (where the character stands)
  kOverlaid,     // the stick figure drawn over the character, always visible
  kSideBySide,   // the stick figure next to the character, the same size
};

struct ViewportScene {
  ViewportLayout layout = ViewportLayout::kCharacter;
  // The character's pose in the joint order given to set_character (e.g.
  // sample_clip_pose); empty: its rest pose.
  CharacterPose character_pose;
  // The generated skeleton's frame in viewer axes (StickFigureMotion::frame);
  // empty: no stick figure.
  StickFigureFrame stick_figure;
  OrbitCamera camera;
  bool show_grid = true;
  // The body's capsules (ViewportRenderer::set_character's) over the character.
  bool show_body_capsules = false;
  glm::vec3 background{0.16f, 0.17f, 0.19f};  // sRGB
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_VIEWPORT_SCENE_H
