#include "sampler/keyframe_pins.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace c2g2::sampler {
namespace {

torch::Tensor pin_model_space(const KeyframePin& pin, const torch::Tensor& mean_dir_vec) {
  return torch::tensor(pin.pose) - mean_dir_vec;
}

}  // namespace

std::vector<KeyframePin> checked_pins(const GenerationOptions& options, int64_t frames, int64_t pose_dim,
                                      int64_t begin, int64_t end) {
  if (options.pin_radius < 1 || options.pin_radius > kMaxPinRadius)
    fail(ErrorCode::kInvalidArgument, "the pin radius must be in [1, " + std::to_string(kMaxPinRadius) +
                                          "] frames, got " + std::to_string(options.pin_radius));
  std::vector<KeyframePin> out;
  int64_t previous = -1;
  for (const KeyframePin& pin : options.pins) {
    const std::string name = "the pin at frame " + std::to_string(pin.frame);
    if (pin.frame < 0 || pin.frame >= frames)
      fail(ErrorCode::kInvalidArgument, name + " lies outside the take's " + std::to_string(frames) + " frames");
    if (pin.frame <= previous) fail(ErrorCode::kInvalidArgument, "pins must be ascending, one per frame: " + name);
    previous = pin.frame;
    if (static_cast<int64_t>(pin.pose.size()) != pose_dim)
      fail(ErrorCode::kInvalidArgument, name + " has " + std::to_string(pin.pose.size()) + " values, expected " +
                                            std::to_string(pose_dim));
    if (pin.frame < begin || pin.frame >= end) continue;
    for (size_t b = 0; b + 2 < pin.pose.size(); b += 3) {
      const float x = pin.pose[b], y = pin.pose[b + 1], z = pin.pose[b + 2];
      const float length = std::sqrt(x * x + y * y + z * z);
      if (!std::isfinite(length) || length < 1e-6f)
        fail(ErrorCode::kInvalidArgument, name + ": bone " + std::to_string(b / 3) + " is zero or not finite");
    }
    out.push_back(pin);
  }
  return out;
}

std::vector<bool> pin_regions(const std::vector<KeyframePin>& pins, int64_t radius, int64_t frames) {
  std::vector<bool> regenerate(static_cast<size_t>(frames), false);
  for (const KeyframePin& pin : pins)
    for (int64_t f = std::max<int64_t>(0, pin.frame - radius); f <= std::min(frames - 1, pin.frame + radius); ++f)
      regenerate[static_cast<size_t>(f)] = true;
  for (const KeyframePin& pin : pins) regenerate[static_cast<size_t>(pin.frame)] = false;
  return regenerate;
}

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
  constexpr double kPi = 3.14159265358979323846;
  for (int64_t f = 0; f < frames; ++f) {
    if (!regenerated[static_cast<size_t>(f)]) continue;
    torch::Tensor correction = torch::zeros_like(take[f]);
    double weight_sum = 0;
    for (size_t i = 0; i < pins.size(); ++i) {
      const int64_t d = std::abs(f - pins[i].frame);
      if (d > radius) continue;
      const double w = 0.5 * (1.0 + std::cos(kPi * static_cast<double>(d) / static_cast<double>(radius + 1)));
      correction += misses[i] * w;
      weight_sum += w;
    }
    if (weight_sum == 0) continue;
    take[f] += correction / std::max(1.0, weight_sum);
  }
  for (const KeyframePin& pin : pins) take[pin.frame] = pin_model_space(pin, mean_dir_vec);
}

}  // namespace c2g2::sampler
