// Forward kinematics of the TED Expressive upper body for procedural motion:
// a handful of joint angles → one unit direction per bone. Every bone is
// rotated, never stretched, so positions rebuilt with any bone lengths keep
// those lengths exactly. The rest directions are the skeleton's mean_dir_vec
// (normalised), i.e. the dataset's mean pose.
//
// Axes are the skeleton's (y down, +x the character's left, +z back); the
// angles below are named in the character's terms so callers need not care.
#pragma once

#include <array>

#include "motion/skeleton.h"

namespace c2g2 {

// Fingers in the skeleton's order: index, middle, pinky, ring, thumb.
constexpr int kFingerCount = 5;

struct ArmPose {
  double raise = 0.0;       // shoulder flexion, radians; + lifts the arm forward
  double abduct = 0.0;      // + swings the arm out to its own side
  double elbow = 0.0;       // elbow flexion relative to rest; + brings the hand up
  double wrist = 0.0;       // wrist flexion about the elbow's hinge axis
  std::array<double, kFingerCount> curl{};  // per-joint finger flexion; + closes, − opens
};

struct BodyPose {
  double spine_pitch = 0.0;  // + leans forward
  double spine_roll = 0.0;   // + leans to the character's right
  double head_pitch = 0.0;   // + nods down
  double head_yaw = 0.0;     // + turns to the character's left
  ArmPose left;
  ArmPose right;
};

class UpperBodyRig {
 public:
  // Elbow flexion (angle between upper arm and forearm) is kept in this range
  // whatever ArmPose::elbow asks: the arm never locks straight or folds past
  // what a relaxed arm does, and never hyperextends.
  static constexpr double kMinElbowFlexion = 0.35;  // ≈ 20°
  static constexpr double kMaxElbowFlexion = 2.5;   // ≈ 143°

  // Throws kInvalidArgument unless `spec` is TED Expressive.
  explicit UpperBodyRig(const SkeletonSpec& spec);

  // Writes bones × 3 unit vectors.
  void unit_directions(const BodyPose& pose, float* out) const;

 private:
  struct Vec3 {
    double x, y, z;
  };
  struct Arm {
    int upper, forearm, first_hand_bone;  // bone indices; the hand is 15 bones
    double side;                          // +1 left (+x), −1 right
    Vec3 hinge;                           // elbow axis at rest
    double rest_flexion;
    std::array<Vec3, kFingerCount> curl_axis;
  };

  void pose_arm(const Arm& arm, const ArmPose& pose, const BodyPose& body, float* out) const;
  static Vec3 rotate(const Vec3& v, const Vec3& axis, double angle);
  // The spine's lean, applied last to every bone: the body turns as a whole.
  static Vec3 lean(const Vec3& v, const BodyPose& body);
  static void store(float* out, int bone, const Vec3& v);

  std::array<Vec3, 42> rest_{};
  Arm left_{};
  Arm right_{};
};

}  // namespace c2g2
