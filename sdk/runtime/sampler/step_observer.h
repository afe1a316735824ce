// Hooks the samplers call once per reverse step: progress/cancellation for
// users, and trajectory capture for conformance tests.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>

namespace c2g2::sampler {

struct StepHooks {
  // Called before each step with (steps done, steps total); returning false
  // cancels the run (the sampler throws ErrorCode::kCancelled).
  std::function<bool(int64_t done, int64_t total)> progress;
  // Called after the network at step t with the x_t it saw and its raw
  // doubled-batch output.
  std::function<void(int64_t t, const torch::Tensor& x_t, const torch::Tensor& net_out)> trajectory;
};

}  // namespace c2g2::sampler
