#include "motion/frame_steps.h"

#include <cmath>

namespace c2g2 {

std::vector<double> frame_step_degrees(const float* dirs, int64_t frames, int64_t pose_dim) {
  std::vector<double> steps;
  for (int64_t f = 1; f < frames; ++f) {
    double mean = 0;
    for (int64_t b = 0; b + 3 <= pose_dim; b += 3) {
      const float* p = dirs + (f - 1) * pose_dim + b;
      const float* q = dirs + f * pose_dim + b;
      const double dot = double(p[0]) * q[0] + double(p[1]) * q[1] + double(p[2]) * q[2];
      const double cross_x = double(p[1]) * q[2] - double(p[2]) * q[1];
      const double cross_y = double(p[2]) * q[0] - double(p[0]) * q[2];
      const double cross_z = double(p[0]) * q[1] - double(p[1]) * q[0];
      // atan2 of |p × q| and p · q: exact for small angles, any lengths.
      const double angle = std::atan2(std::sqrt(cross_x * cross_x + cross_y * cross_y + cross_z * cross_z), dot);
      mean += angle / double(pose_dim / 3);
    }
    steps.push_back(mean * 180.0 / M_PI);
  }
  return steps;
}

}  // namespace c2g2
