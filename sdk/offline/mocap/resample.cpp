#include "mocap/resample.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace c2g2 {

Resampled resample_linear(const float* values, int64_t frames, size_t width, double duration_s, double target_fps) {
  if (frames < 1 || !values) fail(ErrorCode::kInvalidArgument, "resample_linear: no frames");
  if (!(duration_s > 0 && std::isfinite(duration_s)) || !(target_fps > 0 && std::isfinite(target_fps)))
    fail(ErrorCode::kInvalidArgument, "resample_linear: duration " + std::to_string(duration_s) + " s and rate " +
                                          std::to_string(target_fps) + " fps must be positive");
  Resampled out;
  if (frames == 1) {
    out.frames = 1;
    out.values.assign(values, values + width);
    return out;
  }
  const double n = static_cast<double>(frames);
  const double step = n / (target_fps * duration_s);
  // np.arange(0, n, step) has ceil(n / step) elements.
  const double count = std::ceil(n / step);
  if (count > 1e9) fail(ErrorCode::kInvalidArgument, "resample_linear: " + std::to_string(count) + " frames is too many");
  out.frames = static_cast<int64_t>(count);
  out.values.resize(static_cast<size_t>(out.frames) * width);
  for (int64_t k = 0; k < out.frames; ++k) {
    const double t = static_cast<double>(k) * step;
    const int64_t i = std::min<int64_t>(static_cast<int64_t>(t), frames - 2);
    const double w = t - static_cast<double>(i);
    const float* a = values + static_cast<size_t>(i) * width;
    const float* b = a + width;
    float* o = out.values.data() + static_cast<size_t>(k) * width;
    for (size_t c = 0; c < width; ++c) o[c] = static_cast<float>(a[c] + w * (static_cast<double>(b[c]) - a[c]));
  }
  return out;
}

}  // namespace c2g2
