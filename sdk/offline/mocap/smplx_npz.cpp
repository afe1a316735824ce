#include "mocap/smplx_npz.h"

#include <cmath>

#include "core/error.h"
#include "motion/rotations.h"

namespace c2g2 {
namespace {

constexpr int kParents[kSmplxJoints] = {-1, 0,  0,  0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  9,
                                        9,  12, 13, 14, 16, 17, 18, 19, 15, 15, 15, 20, 25, 26,
                                        20, 28, 29, 20, 31, 32, 20, 34, 35, 20, 37, 38, 21, 40,
                                        41, 21, 43, 44, 21, 46, 47, 21, 49, 50, 21, 52, 53};

SourceSkeleton make_skeleton() {
  SourceSkeleton s;
  s.joint_names = {"pelvis",      "left_hip",     "right_hip",      "spine1",         "left_knee",
                   "right_knee",  "spine2",       "left_ankle",     "right_ankle",    "spine3",
                   "left_foot",   "right_foot",   "neck",           "left_collar",    "right_collar",
                   "head",        "left_shoulder", "right_shoulder", "left_elbow",    "right_elbow",
                   "left_wrist",  "right_wrist",  "jaw",            "left_eye",       "right_eye"};
  for (const char* side : {"left_", "right_"})
    for (const char* finger : {"index", "middle", "pinky", "ring", "thumb"})
      for (int i = 1; i <= 3; ++i) s.joint_names.push_back(std::string(side) + finger + std::to_string(i));
  s.parents.assign(std::begin(kParents), std::end(kParents));
  return s;
}

// Metres. Torso, arms and fingers take the TED Expressive bone lengths
// (spine3→neck 0.26, neck→shoulder 0.22 along TED's mean shoulder direction,
// upper arm 0.36, forearm 0.33, finger bones as the table); legs and head
// are round anatomical values, which only move joints the TED layout ignores.
const glm::dvec3 kRest[kSmplxJoints] = {
    {0, 0, 0},  // pelvis
    {0.06, -0.09, 0},  // left_hip
    {-0.06, -0.09, 0},  // right_hip
    {0, 0.11, 0},  // spine1
    {0.06, -0.47, 0},  // left_knee
    {-0.06, -0.47, 0},  // right_knee
    {0, 0.24, 0},  // spine2
    {0.06, -0.87, -0.03},  // left_ankle
    {-0.06, -0.87, -0.03},  // right_ankle
    {0, 0.3, 0},  // spine3
    {0.06, -0.92, 0.09},  // left_foot
    {-0.06, -0.92, 0.09},  // right_foot
    {0, 0.56, 0},  // neck
    {0.07, 0.46, 0},  // left_collar
    {-0.07, 0.46, 0},  // right_collar
    {0, 0.65, 0.02},  // head
    {0.2091, 0.4958, 0.0239},  // left_shoulder
    {-0.2091, 0.4958, 0.0239},  // right_shoulder
    {0.5691, 0.4958, 0.0239},  // left_elbow
    {-0.5691, 0.4958, 0.0239},  // right_elbow
    {0.8991, 0.4958, 0.0239},  // left_wrist
    {-0.8991, 0.4958, 0.0239},  // right_wrist
    {0, 0.62, 0.08},  // jaw
    {0.032, 0.685, 0.105},  // left_eye
    {-0.032, 0.685, 0.105},  // right_eye
    {1.0334, 0.4958, 0.0507},  // left_index1
    {1.0765, 0.4958, 0.0594},  // left_index2
    {1.1069, 0.4958, 0.0654},  // left_index3
    {1.043, 0.4958, 0.0282},  // left_middle1
    {1.085, 0.4958, 0.0295},  // left_middle2
    {1.118, 0.4958, 0.0304},  // left_middle3
    {1.0217, 0.4958, -0.0092},  // left_pinky1
    {1.0477, 0.4958, -0.0163},  // left_pinky2
    {1.0728, 0.4958, -0.023},  // left_pinky3
    {1.0321, 0.4958, 0.0079},  // left_ring1
    {1.0708, 0.4958, 0.0033},  // left_ring2
    {1.1036, 0.4958, -0.0007},  // left_ring3
    {0.9405, 0.4774, 0.0745},  // left_thumb1
    {0.9721, 0.4732, 0.1019},  // left_thumb2
    {0.9992, 0.4696, 0.1254},  // left_thumb3
    {-1.0334, 0.4958, 0.0507},  // right_index1
    {-1.0765, 0.4958, 0.0594},  // right_index2
    {-1.1069, 0.4958, 0.0654},  // right_index3
    {-1.043, 0.4958, 0.0282},  // right_middle1
    {-1.085, 0.4958, 0.0295},  // right_middle2
    {-1.118, 0.4958, 0.0304},  // right_middle3
    {-1.0217, 0.4958, -0.0092},  // right_pinky1
    {-1.0477, 0.4958, -0.0163},  // right_pinky2
    {-1.0728, 0.4958, -0.023},  // right_pinky3
    {-1.0321, 0.4958, 0.0079},  // right_ring1
    {-1.0708, 0.4958, 0.0033},  // right_ring2
    {-1.1036, 0.4958, -0.0007},  // right_ring3
    {-0.9405, 0.4774, 0.0745},  // right_thumb1
    {-0.9721, 0.4732, 0.1019},  // right_thumb2
    {-0.9992, 0.4696, 0.1254},  // right_thumb3
};

[[noreturn]] void bad(const std::string& label, const std::string& why) {
  fail(ErrorCode::kParse, label + ": not a usable SMPL-X motion: " + why);
}

void check_finite(const NpyArray& a, const std::string& label, const std::string& key, size_t width) {
  for (size_t i = 0; i < a.values.size(); ++i)
    if (!std::isfinite(a.values[i]))
      bad(label, "'" + key + "' value at frame " + std::to_string(i / width) + ", column " +
                     std::to_string(i % width) + " is not finite");
}

}  // namespace

const SourceSkeleton& smplx_skeleton() {
  static const SourceSkeleton skeleton = make_skeleton();
  return skeleton;
}

const std::vector<glm::dvec3>& smplx_rest_positions() {
  static const std::vector<glm::dvec3> rest(std::begin(kRest), std::end(kRest));
  return rest;
}

SmplxMotion read_smplx_npz(const std::string& path) {
  return smplx_motion_from_npz(read_npz(path, {"poses", "trans", "mocap_frame_rate", "mocap_framerate"}), path);
}

SmplxMotion smplx_motion_from_npz(const NpzFile& npz, const std::string& label) {
  SmplxMotion m;
  m.keys = npz.keys;
  const auto poses = npz.arrays.find("poses");
  if (poses == npz.arrays.end()) bad(label, "it has no 'poses' array");
  const NpyArray& p = poses->second;
  const int64_t width = 3 * kSmplxJoints;
  const bool flat = p.shape.size() == 2 && p.shape[1] == width;
  const bool split = p.shape.size() == 3 && p.shape[1] == kSmplxJoints && p.shape[2] == 3;
  if (!flat && !split)
    bad(label, "'poses' has shape " + p.shape_string() + "; expected (frames, 165) or (frames, 55, 3): the 55 SMPL-X joints");
  m.frames = p.shape[0];
  if (m.frames < 1) bad(label, "'poses' has no frames");
  check_finite(p, label, "poses", static_cast<size_t>(width));
  m.poses = p.values;

  m.trans.assign(static_cast<size_t>(m.frames) * 3, 0.0);
  if (const auto t = npz.arrays.find("trans"); t != npz.arrays.end()) {
    if (t->second.shape != std::vector<int64_t>{m.frames, 3})
      bad(label, "'trans' has shape " + t->second.shape_string() + "; expected (" + std::to_string(m.frames) + ", 3)");
    check_finite(t->second, label, "trans", 3);
    m.trans = t->second.values;
  }
  for (const char* key : {"mocap_frame_rate", "mocap_framerate"}) {
    const auto r = npz.arrays.find(key);
    if (r == npz.arrays.end()) continue;
    if (r->second.numel() != 1) bad(label, std::string("'") + key + "' has shape " + r->second.shape_string() + "; expected a scalar");
    m.fps = r->second.values[0];
    if (!(m.fps > 0 && m.fps <= 1000)) bad(label, std::string("'") + key + "' is " + std::to_string(m.fps) + ", outside (0, 1000]");
    break;
  }
  return m;
}

void smplx_pose(const SmplxMotion& motion, int64_t frame, SourcePose& pose) {
  if (frame < 0 || frame >= motion.frames)
    fail(ErrorCode::kInvalidArgument, "smplx_pose: frame " + std::to_string(frame) + " is outside [0, " +
                                          std::to_string(motion.frames) + ")");
  pose.positions.resize(kSmplxJoints);
  pose.rotations.resize(kSmplxJoints);
  const double* aa = motion.poses.data() + static_cast<size_t>(frame) * 3 * kSmplxJoints;
  const double* t = motion.trans.data() + static_cast<size_t>(frame) * 3;
  for (int j = 0; j < kSmplxJoints; ++j) {
    const glm::dmat3 local = axis_angle_rotation({aa[3 * j], aa[3 * j + 1], aa[3 * j + 2]});
    const int p = kParents[j];
    if (p < 0) {
      pose.positions[j] = glm::dvec3(t[0], t[1], t[2]);
      pose.rotations[j] = local;
    } else {
      pose.positions[j] = pose.positions[p] + pose.rotations[p] * (kRest[j] - kRest[p]);
      pose.rotations[j] = pose.rotations[p] * local;
    }
  }
}

}  // namespace c2g2
