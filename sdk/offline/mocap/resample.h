// Frame-rate conversion of joint positions exactly as the official
// preprocessing does it (reference spec §2.4 step 1): with n source frames
// lasting `duration_s`, the new samples sit at the fractional source frames
// 0, s, 2s, … < n with s = n / (target_fps · duration_s), each the linear
// interpolation of its two neighbours; past the last frame the last segment
// is extended (scipy interp1d with fill_value="extrapolate").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace c2g2 {

struct Resampled {
  int64_t frames = 0;
  std::vector<float> values;  // frames × width
};

// `values` holds frames × width; a single frame is returned as it is (it has
// no segment to interpolate). Throws kInvalidArgument for non-positive
// durations or rates.
Resampled resample_linear(const float* values, int64_t frames, size_t width, double duration_s, double target_fps);

}  // namespace c2g2
