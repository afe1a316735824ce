#include "motion/motion_io.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "io/atomic_file.h"

namespace c2g2 {

MotionFileFormat motion_format_for_path(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") return MotionFileFormat::kJson;
  if (ext == ".c2m") return MotionFileFormat::kC2m;
  fail(ErrorCode::kInvalidArgument, path + ": unknown motion file extension '" + ext + "' (expected .json or .c2m)");
}

void write_motion(const std::string& path, const Motion& motion, const MotionWriteOptions& options) {
  const MotionFileFormat format = motion_format_for_path(path);
  motion.validate(path);
  write_file_atomic(
      path, format == MotionFileFormat::kJson ? encode_motion_json(motion, options) : encode_motion_c2m(motion));
}

Motion read_motion(const std::string& path) {
  if (motion_format_for_path(path) == MotionFileFormat::kJson)
    return decode_motion_json(read_file(path, kMaxMotionJsonBytes), path);
  return decode_motion_c2m(read_file(path, max_motion_c2m_bytes()), path);
}

}  // namespace c2g2
