// The two skeletons C2G2 generates, with the constants of the official code
// (reference spec §2.1–2.3): joint layout, bone pairs in direction-vector
// order, reconstruction lengths, mean_dir_vec and mean_pose.
//
// Axes are those of the training data, never remapped here. Both datasets are
// right-handed with y pointing down, but they face opposite ways:
//   ted_expressive (ExPose camera frame): +x = character's left,  +z = back
//   ted_gesture (Yoon's lifted poses):    +x = character's right, +z = forward
// Evidence: the mean forearm and nose vectors point −z (Expressive) and +z
// (Gesture); Expressive joint 2 ("left shoulder" in the official code) lies at
// +x; TED Gesture follows the left-before-right joint order of its 3-D lifting
// and puts joints 4–6 at −x. A renderer that wants one frame for both turns
// TED Gesture by 180° about y (x → −x, z → −z).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace c2g2 {

enum class SkeletonKind { kTedGesture, kTedExpressive };

struct Bone {
  int parent;     // joint index
  int child;      // joint index
  double length;  // rebuilds joints from unit vectors (§2.2); a Python float
                  // in the official code, so double keeps its arithmetic exact
};

// Which way each positive axis points, in the character's own terms.
struct AxisConvention {
  const char* x;  // "left" | "right"
  const char* y;  // "down"
  const char* z;  // "forward" | "back"
};

struct SkeletonSpec {
  SkeletonKind kind;
  std::string name;                      // "ted_gesture" | "ted_expressive"
  std::vector<std::string> joint_names;  // snake_case, index = joint id
  std::vector<Bone> bones;               // direction-vector order; parents come first
  std::vector<float> mean_dir_vec;       // bones × 3
  std::vector<float> mean_pose;          // joints × 3 (root not at the origin)
  AxisConvention axes;

  int joint_count() const { return static_cast<int>(joint_names.size()); }
  int bone_count() const { return static_cast<int>(bones.size()); }
  int dir_vec_width() const { return 3 * bone_count(); }  // D of the spec
  // Throws kInvalidArgument naming the skeleton when the joint is unknown.
  int joint_index(const std::string& joint_name) const;
};

const SkeletonSpec& skeleton_spec(SkeletonKind kind);
std::optional<SkeletonKind> find_skeleton_kind(const std::string& name);
// Throws kInvalidArgument listing the known names.
SkeletonKind skeleton_kind_from_name(const std::string& name);
// "ted_gesture, ted_expressive", for error messages.
std::string known_skeleton_names();

}  // namespace c2g2
