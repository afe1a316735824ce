// The one check of bone vectors that enter the SDK (seed poses, pins, the mean
// pose, speaker profiles and reference frames): every vector finite and of a
// length within the bounds of core/limits.h.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace c2g2 {

struct BoneVectorBounds {
  double min_length = 0.0;  // 0: a zero vector is allowed
  double max_length = 0.0;
};

// The first vector of `values` (`count` floats, frames × bones × 3) that is not
// finite or whose length lies outside `bounds`, described as
// "bone 5 of frame 2 is NaN" / "bone 5 is 3e+38 long, more than the limit
// of 10"; nothing
// when every vector is usable. `bones` names frames when `count` holds several.
std::optional<std::string> bone_vector_problem(const float* values, size_t count, size_t bones,
                                               const BoneVectorBounds& bounds);

}  // namespace c2g2
