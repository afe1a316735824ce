#include "model/bone_length_bound.h"

#include <cmath>

namespace c2g2::model {

torch::Tensor bound_bone_lengths(const torch::Tensor& real, const torch::Tensor& reference_frame, double max_ratio) {
  const torch::Tensor bones = real.view({real.size(0), real.size(1), -1, 3});
  const torch::Tensor length = bones.norm(2, -1, /*keepdim=*/true);
  const torch::Tensor ref = reference_frame.view({reference_frame.size(0), 1, -1, 3}).norm(2, -1, /*keepdim=*/true);
  const torch::Tensor bounded = torch::max(torch::min(length, ref * max_ratio), ref / max_ratio);
  const torch::Tensor scale = torch::where(ref > 0, bounded / length.clamp_min(1e-12), torch::ones_like(length));
  return (bones * scale).view(real.sizes());
}

bool on_bone_length_bound(double length_ratio, double max_ratio) {
  return std::abs(std::log(length_ratio)) >= std::log(max_ratio) * (1.0 - 1e-5);
}

}  // namespace c2g2::model
