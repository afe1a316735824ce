#include "sampler/keyframe_pins.h"

#include <algorithm>

#include "sampler/repaint_regions.h"

namespace c2g2::sampler {
namespace {

torch::Tensor pin_model_space(const KeyframePin& pin, const torch::Tensor& mean_dir_vec) {
  return torch::tensor(pin.pose) - mean_dir_vec;
}

}  // namespace

torch::Tensor with_pins_written(const torch::Tensor& take, const std::vector<KeyframePin>& pins,
                                const torch::Tensor& mean_dir_vec) {
  torch::Tensor out = take.clone();
  for (const KeyframePin& pin : pins) out[pin.frame] = pin_model_space(pin, mean_dir_vec);
  return out;
}

void apply_pins(torch::Tensor& take, const torch::Tensor& decoded, const std::vector<bool>& regenerated,
                const std::vector<KeyframePin>& pins, int64_t radius, const torch::Tensor& mean_dir_vec) {
  if (pins.empty()) return;
  const int64_t frames = take.size(0);
  std::vector<torch::Tensor> misses;
  for (const KeyframePin& pin : pins) misses.push_back(pin_model_space(pin, mean_dir_vec) - decoded[pin.frame]);
  for (int64_t f = 0; f < frames; ++f) {
    if (!regenerated[static_cast<size_t>(f)]) continue;
    torch::Tensor correction = torch::zeros_like(take[f]);
    double weight_sum = 0;
    for (size_t i = 0; i < pins.size(); ++i) {
      const double w = pin_weight(f - pins[i].frame, radius);
      if (w == 0) continue;
      correction += misses[i] * w;
      weight_sum += w;
    }
    if (weight_sum == 0) continue;
    take[f] += correction / std::max(1.0, weight_sum);
  }
  for (const KeyframePin& pin : pins) take[pin.frame] = pin_model_space(pin, mean_dir_vec);
}

}  // namespace c2g2::sampler
