// Animation clips read from a glTF character, so generated gestures can be
// layered over an existing idle or locomotion clip. Sampling follows the glTF
// rules: STEP, LINEAR (slerp for rotations) and CUBICSPLINE (Hermite, then
// normalised for rotations); times outside the keys hold the end values, and
// sample_clip() loops the clip over its duration.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

enum class ClipInterpolation { kStep, kLinear, kCubicSpline };

struct ClipChannel {
  int joint = -1;  // CharacterSkeleton joint index
  enum class Path { kTranslation, kRotation } path = Path::kRotation;
  ClipInterpolation interpolation = ClipInterpolation::kLinear;
  std::vector<float> times;   // seconds, increasing
  std::vector<float> values;  // keys × (3 | 4), × 3 for CUBICSPLINE (in-tangent, value, out-tangent)
};

struct GltfClip {
  std::string name;
  double duration = 0.0;  // last key time over all channels
  std::vector<ClipChannel> channels;
};

// The clip's pose at `time_s` (looped over the clip's duration): the rest
// pose where a joint has no channel. `rotations` / `translations` must hold
// the rest values on entry and have one entry per joint.
void sample_clip(const GltfClip& clip, double time_s, std::vector<glm::dquat>& rotations,
                 std::vector<glm::dvec3>& translations);

// Throws kInvalidArgument listing the names when the clip is absent.
const GltfClip& find_clip(const std::vector<GltfClip>& clips, const std::string& name, const std::string& label);

}  // namespace c2g2
