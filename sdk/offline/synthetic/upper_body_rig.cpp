#include "synthetic/upper_body_rig.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace c2g2 {
namespace {

// Bone indices of TED Expressive (reference spec §2.1).
constexpr int kLeftUpperArm = 3, kLeftForearm = 4, kLeftHand = 5;
constexpr int kRightUpperArm = 20, kRightForearm = 21, kRightHand = 22;
constexpr int kFirstHeadBone = 37;
constexpr int kBoneCount = 42;
constexpr int kBonesPerFinger = 3;
// How much of a finger's curl each of its three joints takes: the knuckle
// moves less than the two distal joints, as in a relaxed hand.
constexpr double kCurlShare[kBonesPerFinger] = {0.5, 1.0, 1.0};

}  // namespace

void UpperBodyRig::store(float* out, int bone, const Vec3& v) {
  out[3 * bone] = static_cast<float>(v.x);
  out[3 * bone + 1] = static_cast<float>(v.y);
  out[3 * bone + 2] = static_cast<float>(v.z);
}

UpperBodyRig::Vec3 UpperBodyRig::rotate(const Vec3& v, const Vec3& a, double angle) {
  // Rodrigues' formula; `a` is a unit axis, right-handed.
  const double c = std::cos(angle), s = std::sin(angle);
  const double d = a.x * v.x + a.y * v.y + a.z * v.z;
  const Vec3 cr{a.y * v.z - a.z * v.y, a.z * v.x - a.x * v.z, a.x * v.y - a.y * v.x};
  return {v.x * c + cr.x * s + a.x * d * (1 - c), v.y * c + cr.y * s + a.y * d * (1 - c),
          v.z * c + cr.z * s + a.z * d * (1 - c)};
}

UpperBodyRig::Vec3 UpperBodyRig::lean(const Vec3& v, const BodyPose& body) {
  // About +x a positive angle swings "up" (−y) towards −z, forward; about +z
  // it swings "up" towards +x, the character's left, so a right roll is −.
  return rotate(rotate(v, {1, 0, 0}, body.spine_pitch), {0, 0, 1}, -body.spine_roll);
}

UpperBodyRig::UpperBodyRig(const SkeletonSpec& spec) {
  if (spec.kind != SkeletonKind::kTedExpressive || spec.bone_count() != kBoneCount)
    fail(ErrorCode::kInvalidArgument, "UpperBodyRig: procedural motion needs the ted_expressive skeleton");
  const auto unit = [](Vec3 v) {
    const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return Vec3{v.x / n, v.y / n, v.z / n};
  };
  const auto cross = [](const Vec3& a, const Vec3& b) {
    return Vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  for (int b = 0; b < kBoneCount; ++b) {
    const float* m = spec.mean_dir_vec.data() + 3 * b;
    rest_[b] = unit({m[0], m[1], m[2]});
  }
  const auto make_arm = [&](int upper, int forearm, int hand, double side) {
    Arm arm{upper, forearm, hand, side, unit(cross(rest_[upper], rest_[forearm])), 0.0, {}};
    const Vec3& u = rest_[upper];
    const Vec3& f = rest_[forearm];
    arm.rest_flexion = std::acos(std::clamp(u.x * f.x + u.y * f.y + u.z * f.z, -1.0, 1.0));
    for (int finger = 0; finger < kFingerCount; ++finger) {
      // The plane a finger curls in is the one its rest chain already bends in.
      const Vec3& base = rest_[hand + kBonesPerFinger * finger];
      const Vec3& tip = rest_[hand + kBonesPerFinger * finger + 2];
      arm.curl_axis[finger] = unit(cross(base, tip));
    }
    return arm;
  };
  left_ = make_arm(kLeftUpperArm, kLeftForearm, kLeftHand, +1.0);
  right_ = make_arm(kRightUpperArm, kRightForearm, kRightHand, -1.0);
}

void UpperBodyRig::pose_arm(const Arm& arm, const ArmPose& pose, const BodyPose& body, float* out) const {
  const double flexion = std::clamp(arm.rest_flexion + pose.elbow, kMinElbowFlexion, kMaxElbowFlexion);
  const double elbow = flexion - arm.rest_flexion;
  // Rotating the forearm about hinge = upper × forearm by +θ opens the angle
  // between the two, i.e. flexes the elbow. The shoulder then carries the arm:
  // forward flexion is −θ about +x (which would swing "down" to the back),
  // abduction turns about z towards the arm's own side.
  const auto shoulder = [&](const Vec3& v) {
    return lean(rotate(rotate(v, {1, 0, 0}, -pose.raise), {0, 0, 1}, -arm.side * pose.abduct), body);
  };
  store(out, arm.upper, shoulder(rest_[arm.upper]));
  store(out, arm.forearm, shoulder(rotate(rest_[arm.forearm], arm.hinge, elbow)));
  for (int finger = 0; finger < kFingerCount; ++finger) {
    double curl = 0.0;
    for (int k = 0; k < kBonesPerFinger; ++k) {
      const int bone = arm.first_hand_bone + kBonesPerFinger * finger + k;
      curl += kCurlShare[k] * pose.curl[finger];  // each joint adds to the ones before it
      const Vec3 in_hand = rotate(rest_[bone], arm.curl_axis[finger], curl);
      store(out, bone, shoulder(rotate(rotate(in_hand, arm.hinge, pose.wrist), arm.hinge, elbow)));
    }
  }
}

void UpperBodyRig::unit_directions(const BodyPose& pose, float* out) const {
  for (int b = 0; b < kLeftUpperArm; ++b) store(out, b, lean(rest_[b], pose));  // spine and shoulder girdle
  for (int b = kFirstHeadBone; b < kBoneCount; ++b)
    store(out, b, lean(rotate(rotate(rest_[b], {1, 0, 0}, pose.head_pitch), {0, 1, 0}, -pose.head_yaw), pose));
  pose_arm(left_, pose.left, pose, out);
  pose_arm(right_, pose.right, pose, out);
}

}  // namespace c2g2
