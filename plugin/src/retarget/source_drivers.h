// What the retargeter reads from a generated motion: per frame, the bone and
// secondary directions of the TED skeleton in the canonical character frame
// (x the character's left, y up, z forward; right-handed). TED Expressive
// (+x left, +y down, +z back) becomes (x, −y, −z) and TED Gesture (+x right,
// +y down, +z forward) becomes (−x, −y, z): both proper rotations, so
// handedness is kept. Unit and real-length motions give the same directions.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <glm/vec3.hpp>
#include <vector>

#include "motion/motion.h"

namespace c2g2 {

enum class Driver {
  kSpine,         // spine → neck
  kShoulderLine,  // right shoulder → left shoulder
  kFaceForward,   // ears' midpoint → nose (Expressive); neck → nose, made level with the head (Gesture)
  kFaceLateral,   // right → left across eyes and ears (Expressive); from head_top, nose, neck (Gesture)
  // Per side: left first, then right, in this order.
  kLeftClavicle, kLeftUpperArm, kLeftForearm, kLeftHand, kLeftPalm,
  kLeftThumb1, kLeftThumb2, kLeftIndex1, kLeftIndex2, kLeftMiddle1, kLeftMiddle2,
  kLeftRing1, kLeftRing2, kLeftLittle1, kLeftLittle2,
  kRightClavicle, kRightUpperArm, kRightForearm, kRightHand, kRightPalm,
  kRightThumb1, kRightThumb2, kRightIndex1, kRightIndex2, kRightMiddle1, kRightMiddle2,
  kRightRing1, kRightRing2, kRightLittle1, kRightLittle2,
  kCount
};
constexpr int kDriverCount = static_cast<int>(Driver::kCount);
// The right-side twin of a left-side driver.
inline Driver right_of(Driver left) {
  return static_cast<Driver>(static_cast<int>(left) + (static_cast<int>(Driver::kRightClavicle) - static_cast<int>(Driver::kLeftClavicle)));
}

struct SourceDrivers {
  using Frame = std::array<glm::dvec3, kDriverCount>;  // unit vectors
  int64_t frames = 0;
  double fps = 15.0;
  std::array<bool, kDriverCount> present{};  // what the skeleton provides
  std::vector<Frame> values;                 // frames entries
  Frame mean_pose{};                         // the same, of the skeleton's mean pose
  // Per frame, each wrist (left, right) from its own shoulder, in shoulder
  // widths: the distance between the shoulders with the clavicles along the
  // mean pose, so a shrug does not change the unit. What the proportion fit
  // (proportion_fit.h) places the character's hands by.
  std::vector<std::array<glm::dvec3, 2>> wrists;
  // Arm length (upper arm + forearm) per shoulder width, over the take.
  double arm_per_shoulder_width = 0.0;

  const glm::dvec3& at(int64_t frame, Driver d) const { return values[size_t(frame)][size_t(d)]; }
};

// A driver that is one bone of the TED skeleton: the direction from one joint to the other.
struct BoneDriver {
  Driver driver;
  std::string from, to;  // joint names of the skeleton
};
// The bone drivers `skeleton` provides (spine, clavicles, arms; TED Expressive
// also hands and fingers), in Driver order per side.
std::vector<BoneDriver> bone_drivers(SkeletonKind skeleton);

// One TED vector or position in the canonical character frame.
glm::dvec3 ted_to_character_axes(SkeletonKind skeleton, const float* v);

// A vector too short to have a direction takes the previous frame's (the
// mean pose's at frame 0), so every value is a unit vector.
SourceDrivers source_drivers(const Motion& motion);

// Throws kInvalidArgument "<label>: ..." unless `motion` is consistent
// (Motion::validate) and every bone vector is finite and at most
// kMaxBoneLength long: the motion format keeps any float32, but a vector of
// 3e38 has no rotation to give a character.
void check_retargetable(const Motion& motion, const std::string& label);

}  // namespace c2g2
