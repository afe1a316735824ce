// The generated TED skeleton (the model's own output, before retargeting)
// drawn as a stick figure: its joint positions per frame, turned into the
// viewer's axes (y up, facing +z) and placed in the scene.
#ifndef C2G2_VIEWER_RENDER_STICK_FIGURE_H
#define C2G2_VIEWER_RENDER_STICK_FIGURE_H

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/bounds.h"

namespace c2g2::viewer {

// One frame of the figure: joint positions and parents (-1 for the root).
struct StickFigureFrame {
  std::vector<glm::vec3> positions;
  std::vector<int> parents;

  bool empty() const { return positions.empty(); }
};

// A whole generated motion's joints (c2g2_motion_copy_joint_positions and
// c2g2_motion_joint_parents).
struct StickFigureMotion {
  std::string skeleton;  // "ted_expressive" or "ted_gesture"
  bool real_length = false;
  double fps = 15.0;
  std::int64_t frame_count = 0;
  int joint_count = 0;
  std::vector<float> positions;  // frame_count × joint_count × 3, in the skeleton's own axes
  std::vector<int> parents;      // joint_count

  // Frame `frame` (clamped into the motion) in viewer axes, in the motion's
  // units. Throws std::runtime_error for an unknown skeleton or an empty motion.
  StickFigureFrame frame(std::int64_t frame) const;
  // The frame shown at `time_s` (nearest frame at fps).
  StickFigureFrame frame_at_time(double time_s) const;
};

// The TED axes (Expressive: x the character's left, y down, z back; Gesture
// is Expressive turned 180° about y) turned into y up with the figure facing
// +z. Throws std::runtime_error naming an unknown skeleton.
glm::vec3 ted_to_viewer_axes(const std::string& skeleton, const glm::vec3& position);

// How the figure sits in the scene: world = offset + scale × position.
struct StickFigurePlacement {
  float scale = 1.0f;
  glm::vec3 offset{0.0f};

  glm::vec3 apply(const glm::vec3& position) const { return offset + scale * position; }
};

// Human proportions used to size the figure. TED's neck joint is where the
// shoulders branch off, at about 82% of a person's height; its trunk (spine
// to neck) is 0.26 of the 0.36 upper arm, which is about 18.6% of a height.
constexpr float kTrunkPerHeight = 0.135f;
constexpr float kNeckHeightPerHeight = 0.82f;
constexpr float kDefaultHumanHeight = 1.75f;  // metres, when there is no character

enum class StickFigureSite {
  kOver,    // on the character (sized and centred on it)
  kBeside,  // the same size, to the character's left (the viewer's right)
};

// Places `frame` for a character whose rest pose fills `character` (empty:
// a person of kDefaultHumanHeight standing at the origin): the trunk
// (joint 0 → joint 1, spine → neck in both TED skeletons) becomes
// kTrunkPerHeight of the character's height and the neck stands at
// kNeckHeightPerHeight of it, over the character's centre or beside it.
StickFigurePlacement place_stick_figure(const StickFigureFrame& frame, const Bounds& character, StickFigureSite site);

// World-space box of the placed figure.
Bounds placed_bounds(const StickFigureFrame& frame, const StickFigurePlacement& placement);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_STICK_FIGURE_H
