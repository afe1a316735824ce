// Where every random draw of sampling and quantiser resets comes from. Tests
// inject the official implementation's recorded draws; otherwise a seeded
// generator makes runs reproducible (same seed, same motion).
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace c2g2::model {

class NoiseSource {
 public:
  virtual ~NoiseSource() = default;
  // A standard-normal tensor of the given shape (float32, CPU).
  virtual torch::Tensor randn(at::IntArrayRef shape) = 0;
};

class SeededNoise final : public NoiseSource {
 public:
  explicit SeededNoise(uint64_t seed);
  torch::Tensor randn(at::IntArrayRef shape) override;

 private:
  at::Generator generator_;
};

// Draws whose frame rows (dimension 1 of a B×T×C draw) depend only on the
// seed, the draw's number and the row's absolute frame: windows that overlap
// in time get the same noise where they overlap, so a live stream's windows,
// one hop apart, agree instead of each drawing afresh. Other shapes are
// drawn from the seed and the draw's number alone.
class FrameAnchoredNoise final : public NoiseSource {
 public:
  FrameAnchoredNoise(uint64_t seed, int64_t first_frame) : seed_(seed), first_frame_(first_frame) {}
  torch::Tensor randn(at::IntArrayRef shape) override;

 private:
  uint64_t seed_;
  int64_t first_frame_;
  uint64_t draws_ = 0;
};

// One source per sample of a batch: a B×… draw is each source's 1×… draw,
// stacked, so every sample gets what it would get sampled alone.
class BatchedNoise final : public NoiseSource {
 public:
  explicit BatchedNoise(std::vector<NoiseSource*> samples) : samples_(std::move(samples)) {}
  torch::Tensor randn(at::IntArrayRef shape) override;

 private:
  std::vector<NoiseSource*> samples_;
};

// Torch's global generator, which the training loop seeds at every step.
class GlobalGeneratorNoise final : public NoiseSource {
 public:
  torch::Tensor randn(at::IntArrayRef shape) override { return torch::randn(shape); }
};

// Replays draws in order and checks each requested shape against the record.
class RecordedNoise final : public NoiseSource {
 public:
  explicit RecordedNoise(std::vector<torch::Tensor> draws);
  torch::Tensor randn(at::IntArrayRef shape) override;
  size_t used() const { return next_; }
  size_t size() const { return draws_.size(); }

 private:
  std::vector<torch::Tensor> draws_;
  size_t next_ = 0;
};

}  // namespace c2g2::model
