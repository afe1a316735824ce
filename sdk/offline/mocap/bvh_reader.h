// BVH motion capture (Biovision hierarchy): a skeleton of named joints with
// OFFSETs and per-joint CHANNELS, then one line of channel values per frame.
//
// Conventions, those of common readers (Blender, PyMO):
//   * rotation channels are degrees, applied in the order they are listed
//     (Zrotation Xrotation Yrotation gives R = Rz · Rx · Ry, column vectors);
//   * a joint's position channels replace its OFFSET on that axis (the root
//     carries its absolute position), other axes keep the OFFSET;
//   * an End Site becomes a joint named "<parent>_EndSite" with no channels.
// Parsing rejects, with the line number, anything it cannot read exactly:
// unknown keywords, bad nesting, wrong value counts, non-finite numbers,
// truncation, and sizes beyond the limits below.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mocap/source_pose.h"

namespace c2g2 {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
const char* bvh_channel_name(BvhChannel channel);  // "Xposition", …

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into Bvh::joints; -1 for the root
  bool end_site = false;
  glm::dvec3 offset{0.0};
  std::vector<BvhChannel> channels;  // file order
  int first_channel = 0;             // column of channels[0] in a frame row
};

struct Bvh {
  static constexpr uint64_t kMaxFileBytes = uint64_t(2) << 30;
  static constexpr int kMaxJoints = 4096;
  static constexpr int64_t kMaxFrames = int64_t(10) * 3600 * 1000;  // 10 hours at 1000 fps

  std::vector<BvhJoint> joints;  // file order, so parents come first
  int channel_count = 0;
  int64_t frames = 0;
  double frame_time = 0;       // seconds
  std::vector<double> values;  // frames × channel_count, as in the file

  double fps() const { return 1.0 / frame_time; }
  SourceSkeleton skeleton() const;
};

// `label` names the source in error messages (kParse).
Bvh parse_bvh(const std::string& text, const std::string& label);
Bvh read_bvh(const std::string& path);

// Forward kinematics of one frame: world positions and orientations of every
// joint (End Sites included), in the file's units and axes.
void bvh_pose(const Bvh& bvh, int64_t frame, SourcePose& pose);
// All frames: frames × joints × 3.
std::vector<double> bvh_world_positions(const Bvh& bvh);

}  // namespace c2g2
