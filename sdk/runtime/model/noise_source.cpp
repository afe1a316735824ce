#include "model/noise_source.h"

#include <ATen/CPUGeneratorImpl.h>

#include "core/error.h"
#include "core/seed_mix.h"

namespace c2g2::model {

SeededNoise::SeededNoise(uint64_t seed) : generator_(at::make_generator<at::CPUGeneratorImpl>(seed)) {}

torch::Tensor SeededNoise::randn(at::IntArrayRef shape) {
  return at::randn(shape, generator_, torch::TensorOptions().dtype(torch::kFloat32));
}

torch::Tensor FrameAnchoredNoise::randn(at::IntArrayRef shape) {
  const uint64_t draw_seed = mix_seed(seed_, draws_++);
  const auto options = torch::TensorOptions().dtype(torch::kFloat32);
  if (shape.size() != 3) return at::randn(shape, at::make_generator<at::CPUGeneratorImpl>(draw_seed), options);
  torch::Tensor out = torch::empty(shape, options);
  for (int64_t t = 0; t < shape[1]; ++t) {
    at::Generator row = at::make_generator<at::CPUGeneratorImpl>(mix_seed(draw_seed, uint64_t(first_frame_ + t)));
    out.select(1, t).copy_(at::randn({shape[0], shape[2]}, row, options));
  }
  return out;
}

torch::Tensor BatchedNoise::randn(at::IntArrayRef shape) {
  if (shape.empty() || shape[0] != int64_t(samples_.size()))
    fail(ErrorCode::kInternal, "a draw of " + c10::str(shape) + " from the noise of " + std::to_string(samples_.size()) +
                                   " samples");
  std::vector<int64_t> one(shape.begin(), shape.end());
  one[0] = 1;
  std::vector<torch::Tensor> draws;
  for (NoiseSource* sample : samples_) draws.push_back(sample->randn(one));
  return draws.size() == 1 ? draws[0] : torch::cat(draws);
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
