// Conversions between the direction-vector representations of reference spec
// §2.2–2.6. Every array is frames × bones × 3 (or frames × joints × 3 for
// positions), row-major float32, bones in the skeleton's table order.
//
//   model space:  unit vectors minus mean_dir_vec (what the networks see)
//   unit space:   model space plus mean_dir_vec; rebuilt with bone lengths.
//                 Decoded vectors are only approximately unit length and are
//                 used as they are, exactly like the official code.
//   real length:  child − parent offsets of the source data (SRD output).
#pragma once

#include <cstdint>
#include <vector>

#include "motion/skeleton.h"

namespace c2g2 {

// Multiplier the official test script uses to draw real-length vectors.
constexpr double kTestVideoRealLengthMultiplier = 1.2;

// Unit space → positions: root at the origin, then in table order
// pos[child] = pos[parent] + length · v.
std::vector<float> dir_vec_to_joints(const SkeletonSpec& spec, const float* dirs, int64_t frames);
// Real length → positions: pos[child] = pos[parent] + multiplier · v.
std::vector<float> real_length_to_joints(const SkeletonSpec& spec, const float* dirs, int64_t frames,
                                         double multiplier = 1.0);
// Positions → real-length vectors (child − parent), the inverse of the above
// with multiplier 1.
std::vector<float> joints_to_dir_vec(const SkeletonSpec& spec, const float* joints, int64_t frames);

// Model space ↔ unit space, in place.
void add_mean_dir_vec(const SkeletonSpec& spec, float* dirs, int64_t frames);
void subtract_mean_dir_vec(const SkeletonSpec& spec, float* dirs, int64_t frames);

// Scales every bone vector to length 1, in place. A vector too short to have
// a direction (or not finite) takes the bone's mean direction instead, so the
// result is always a valid unit vector.
void normalise_bones(const SkeletonSpec& spec, float* dirs, int64_t frames);

// Length of every bone vector: frames × bones.
std::vector<float> bone_lengths_of(const SkeletonSpec& spec, const float* dirs, int64_t frames);

}  // namespace c2g2
