#include "document/motion_data.h"

#include <stdexcept>

#include "document/sdk_handles.h"

namespace c2g2::viewer {

MotionInfo motion_info(const c2g2_motion* motion) {
  MotionInfo info;
  const char* skeleton = nullptr;
  int32_t bones = 0;
  check(c2g2_motion_skeleton(motion, &skeleton), "reading a motion's skeleton");
  check(c2g2_motion_representation(motion, &info.representation), "reading a motion's representation");
  check(c2g2_motion_fps(motion, &info.fps), "reading a motion's frame rate");
  check(c2g2_motion_frame_count(motion, &info.frames), "reading a motion's frame count");
  check(c2g2_motion_bone_count(motion, &bones), "reading a motion's bone count");
  info.skeleton = skeleton;
  info.pose_dim = bones * 3;
  return info;
}

std::vector<float> motion_dirs(const c2g2_motion* motion) {
  size_t count = 0;
  check(c2g2_motion_copy_dirs(motion, nullptr, 0, &count), "sizing a motion's direction vectors");
  std::vector<float> dirs(count);
  check(c2g2_motion_copy_dirs(motion, dirs.data(), dirs.size(), &count), "copying a motion's direction vectors");
  return dirs;
}

std::vector<float> motion_pose(const c2g2_motion* motion, int64_t frame) {
  const MotionInfo info = motion_info(motion);
  if (frame < 0 || frame >= info.frames)
    throw std::runtime_error("frame " + std::to_string(frame) + " is outside the motion's " +
                             std::to_string(info.frames) + " frames");
  const std::vector<float> dirs = motion_dirs(motion);
  const auto first = dirs.begin() + static_cast<std::ptrdiff_t>(frame * info.pose_dim);
  return std::vector<float>(first, first + info.pose_dim);
}

std::optional<std::string> motion_provenance(const c2g2_motion* motion, const char* key) {
  const char* value = nullptr;
  if (c2g2_motion_provenance(motion, key, &value) != C2G2_OK) return std::nullopt;
  return std::string(value);
}

std::vector<uint8_t> encode_motion(const c2g2_motion* motion, int32_t format) {
  size_t size = 0;
  check(c2g2_motion_encode(motion, format, nullptr, 0, &size), "sizing an encoded motion");
  std::vector<uint8_t> bytes(size);
  check(c2g2_motion_encode(motion, format, bytes.data(), bytes.size(), &size), "encoding a motion");
  bytes.resize(size);
  return bytes;
}

bool motions_bit_equal(const c2g2_motion* a, const c2g2_motion* b) {
  if (a == b) return true;
  if (!a || !b) return false;
  return encode_motion(a, C2G2_MOTION_FORMAT_C2M) == encode_motion(b, C2G2_MOTION_FORMAT_C2M);
}

}  // namespace c2g2::viewer
