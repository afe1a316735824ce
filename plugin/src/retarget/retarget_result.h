// A retargeted take on a character skeleton: per frame, every joint's local
// rotation and translation, and which joints the take animates. The solver
// (retargeter.h) makes it; glTF / BVH export, previews and the C ABI's clips
// read it without depending on the solver.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

// What keeping the hands out of the body did to a take (body_correction.h).
struct BodyCorrectionReport {
  int64_t frames = 0;            // frames of the take
  int64_t frames_corrected = 0;  // where an upper arm turned by more than 0.01°
  double max_deg = 0.0;          // the largest turn
  double mean_deg = 0.0;         // over the corrected frames
  double worst_depth_before = 0.0, worst_depth_after = 0.0;  // deepest overlap, skeleton units
  int64_t frames_overlapping_before = 0, frames_overlapping_after = 0;  // frames with any overlap

  std::string text() const;  // one line for a clip's report
};

// What fitting the hands to the character's proportions did to a take
// (proportion_fit.h). Displacements are of the wrist, from where copying
// directions put it, in the character's shoulder widths.
struct ProportionReport {
  std::string mode;                  // "auto" or "on"
  bool applied = false;              // auto: whether the proportions differ enough
  double source_arm_ratio = 0.0;     // arm length per shoulder width of the generated skeleton
  double character_arm_ratio = 0.0;  // the same of the character (0 when it has no full arm)
  int64_t frames = 0;
  int64_t frames_moved = 0;          // where a hand moved by more than 1% of the shoulder width
  double mean_shift = 0.0;           // over all frames, of the hand that moved more
  double max_shift = 0.0;

  std::string text() const;  // one line for a clip's report
};

struct RetargetResult {
  int64_t frames = 0;
  double fps = 15.0;
  int joints = 0;
  std::vector<glm::dquat> rotations;     // frames × joints, local
  std::vector<glm::dvec3> translations;  // frames × joints, local (rest or base clip)
  std::vector<char> rotation_animated;     // per joint
  std::vector<char> translation_animated;  // per joint (base-clip channels)
  std::optional<ProportionReport> proportions;          // unless the proportion fit was off
  std::optional<BodyCorrectionReport> body_correction;  // when the retarget kept the hands out of the body

  const glm::dquat& rotation(int64_t frame, int joint) const { return rotations[size_t(frame) * size_t(joints) + size_t(joint)]; }
  const glm::dvec3& translation(int64_t frame, int joint) const {
    return translations[size_t(frame) * size_t(joints) + size_t(joint)];
  }
};

}  // namespace c2g2
