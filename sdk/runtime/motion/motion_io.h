// Motion files. The extension picks the format (docs/formats/motion.md):
//   .json  self-describing text, schema assets_schema/motion.schema.json
//   .c2m   compact little-endian binary with a CRC-32, for long clips
// Writes are atomic. Reads validate every field and throw kParse errors that
// name the file and the problem; a read never trusts a size it has not checked.
#pragma once

#include <cstdint>
#include <string>

#include "motion/motion.h"

namespace c2g2 {

struct MotionWriteOptions {
  // JSON only: also store joint positions (derived data for other tools).
  bool include_joints = false;
  // Multiplier for those positions when the motion is real length.
  double joints_real_length_multiplier = 1.0;
};

enum class MotionFileFormat { kJson, kC2m };

// Largest files read_motion accepts. A JSON file this size holds roughly an
// hour of TED Expressive motion; longer clips belong in .c2m, whose bound
// covers Motion::kMaxFrames of the largest skeleton.
constexpr uint64_t kMaxMotionJsonBytes = uint64_t(1) << 30;
uint64_t max_motion_c2m_bytes();

// By extension, case-insensitive; throws kInvalidArgument for anything else.
MotionFileFormat motion_format_for_path(const std::string& path);

void write_motion(const std::string& path, const Motion& motion, const MotionWriteOptions& options = {});
Motion read_motion(const std::string& path);

// In-memory forms; `label` names the source in error messages.
std::string encode_motion_json(const Motion& motion, const MotionWriteOptions& options = {});
Motion decode_motion_json(const std::string& text, const std::string& label);
std::string encode_motion_c2m(const Motion& motion);
Motion decode_motion_c2m(const std::string& bytes, const std::string& label);

}  // namespace c2g2
