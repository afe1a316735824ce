// An exponential moving average of the trained parameters (the recipe's
// ema_decay): what a run writes into its pack when the recipe asks for it.
// The average never feeds back into training, so a run's losses are the same
// with and without it.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace c2g2 {

class ParameterAverage {
 public:
  // Starts at the parameters' current values. decay in [0, 1).
  ParameterAverage(std::vector<torch::Tensor> parameters, double decay);

  // After the optimiser step `step` (0-based): average ← d·average + (1 − d)·θ
  // with d = min(decay, (1 + step) / (10 + step)), so the first steps, far
  // from the trained weights, fade out quickly.
  void update(int64_t step);
  // Exchanges the live parameters and the average (twice restores them).
  void swap();

  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);  // throws c10::Error on a mismatch

  static double effective_decay(double decay, int64_t step);

 private:
  std::vector<torch::Tensor> parameters_, average_;
  double decay_;
};

}  // namespace c2g2
