// Reading a c2g2_motion's shape and numbers into C++ values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "c2g2/c2g2.h"

namespace c2g2::viewer {

struct MotionInfo {
  std::string skeleton;        // "ted_expressive" or "ted_gesture"
  int32_t representation = 0;  // C2G2_REPRESENTATION_UNIT or _REAL_LENGTH
  double fps = 0.0;
  int64_t frames = 0;
  int32_t pose_dim = 0;  // floats per frame (bones × 3)
};

MotionInfo motion_info(const c2g2_motion* motion);
// frames × pose_dim floats.
std::vector<float> motion_dirs(const c2g2_motion* motion);
// The pose_dim floats of one frame; throws when `frame` is outside the motion.
std::vector<float> motion_pose(const c2g2_motion* motion, int64_t frame);
// The motion's provenance entry `key` ("precision", "seed", ...); empty when
// it has none (a streamed take has no provenance).
std::optional<std::string> motion_provenance(const c2g2_motion* motion, const char* key);
// The motion's bytes in `format` (C2G2_MOTION_FORMAT_JSON or _C2M).
std::vector<uint8_t> encode_motion(const c2g2_motion* motion, int32_t format);
// Same bytes when encoded as .c2m: same shape, numbers (bit for bit) and provenance.
bool motions_bit_equal(const c2g2_motion* a, const c2g2_motion* b);

}  // namespace c2g2::viewer
