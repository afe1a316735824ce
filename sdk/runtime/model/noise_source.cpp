#include "model/noise_source.h"

#include <ATen/CPUGeneratorImpl.h>

#include "core/error.h"

namespace c2g2::model {

SeededNoise::SeededNoise(uint64_t seed) : generator_(at::make_generator<at::CPUGeneratorImpl>(seed)) {}

torch::Tensor SeededNoise::randn(at::IntArrayRef shape) {
  return at::randn(shape, generator_, torch::TensorOptions().dtype(torch::kFloat32));
}

RecordedNoise::RecordedNoise(std::vector<torch::Tensor> draws) : draws_(std::move(draws)) {}

torch::Tensor RecordedNoise::randn(at::IntArrayRef shape) {
  if (next_ >= draws_.size())
    fail(ErrorCode::kInternal, "recorded noise exhausted after " + std::to_string(draws_.size()) + " draws");
  const torch::Tensor& draw = draws_[next_];
  if (draw.sizes() != shape)
    fail(ErrorCode::kInternal, "recorded draw " + std::to_string(next_) + " has shape " +
                                   c10::str(draw.sizes()) + ", the sampler asked for " + c10::str(shape));
  ++next_;
  return draw;
}

}  // namespace c2g2::model
