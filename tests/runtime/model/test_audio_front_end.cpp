// The audio encoder's fused front end (first block and second convolution)
// against the same layers run one by one by libtorch: outputs, every
// parameter's gradient and the BatchNorm's running statistics, in training
// and evaluation mode, with batch statistics on demand and with a cumulative
// average; a float64 encoder through libtorch's layers; other inputs are refused.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "core/error.h"
#include "model/audio_encoder.h"

namespace c2g2 {
namespace {

constexpr int64_t kSamples = 36267;

// An encoder whose parameters and statistics are all away from their defaults,
// so a swapped gamma and beta or a missing bias shows; the same every call.
model::AudioEncoder randomised_encoder() {
  torch::manual_seed(5);
  model::AudioEncoder encoder;
  torch::NoGradGuard no_grad;
  for (auto& p : encoder->parameters()) p.copy_(0.2 * torch::randn_like(p));
  for (auto& m : encoder->modules(false))
    if (auto* bn = m->as<torch::nn::BatchNorm1dImpl>()) {
      bn->weight.add_(1.0);
      bn->running_mean.copy_(0.1 * torch::randn_like(bn->running_mean));
      bn->running_var.copy_(0.5 + torch::rand_like(bn->running_var));
    }
  return encoder;
}

// libtorch's layers one by one: the reference.
torch::Tensor layer_by_layer(model::AudioEncoder& encoder, const torch::Tensor& wav) {
  return encoder->feat_extractor->forward(wav.unsqueeze(1)).transpose(1, 2);
}

double relative_difference(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>() / std::max(1e-12, b.abs().max().item<double>());
}

// Each gradient relative to the largest of its layer's weight gradient: a
// bias before a BatchNorm that uses batch statistics has a gradient of zero
// up to rounding, which no relative comparison of its own would pass.
void expect_same_gradients(model::AudioEncoder& fused, model::AudioEncoder& reference, double tolerance) {
  const auto fused_params = fused->named_parameters();
  const auto reference_params = reference->named_parameters();
  for (const auto& item : reference_params) {
    const torch::Tensor& grad = fused_params[item.key()].grad();
    ASSERT_TRUE(grad.defined()) << item.key();
    const std::string layer = item.key().substr(0, item.key().rfind('.'));
    const double scale = reference_params[layer + ".weight"].grad().abs().max().item<double>();
    EXPECT_LT((grad - item.value().grad()).abs().max().item<double>(), tolerance * scale) << item.key();
  }
}

void expect_same_statistics(model::AudioEncoder& fused, model::AudioEncoder& reference) {
  const auto fused_buffers = fused->named_buffers();
  for (const auto& item : reference->named_buffers())
    EXPECT_LT(relative_difference(fused_buffers[item.key()].to(torch::kDouble), item.value().to(torch::kDouble)), 1e-5)
        << item.key();
}

class AudioFrontEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::manual_seed(9);
    wav_ = 0.3 * torch::randn({3, kSamples});
    upstream_ = torch::randn({3, 34, 32});
  }
  // Runs both in the given mode, forward and backward, and compares.
  void compare(bool training) {
    model::AudioEncoder fused = randomised_encoder();
    model::AudioEncoder reference = randomised_encoder();
    fused->train(training);
    reference->train(training);
    const torch::Tensor out = fused(wav_);
    const torch::Tensor expected = layer_by_layer(reference, wav_);
    ASSERT_EQ(out.sizes(), expected.sizes());
    EXPECT_LT(relative_difference(out, expected), 1e-4);
    (out * upstream_).sum().backward();
    (expected * upstream_).sum().backward();
    expect_same_gradients(fused, reference, 1e-3);
    expect_same_statistics(fused, reference);
  }
  torch::Tensor wav_, upstream_;
};

TEST_F(AudioFrontEnd, MatchesTheLayersInTraining) { compare(true); }

TEST_F(AudioFrontEnd, MatchesTheLayersInEvaluation) { compare(false); }

TEST_F(AudioFrontEnd, BatchStatisticsOnDemandLeaveTheRunningOnesAlone) {
  model::AudioEncoder fused = randomised_encoder();
  model::AudioEncoder reference = randomised_encoder();
  model::AudioEncoder untouched = randomised_encoder();
  fused->eval();
  reference->train();  // normalises with the batch's statistics
  torch::NoGradGuard no_grad;
  const torch::Tensor out = fused->forward(wav_, nullptr, /*batch_statistics=*/true);
  EXPECT_LT(relative_difference(out, layer_by_layer(reference, wav_)), 1e-4);
  expect_same_statistics(fused, untouched);
}

TEST_F(AudioFrontEnd, CumulativeAverageAsBatchNormKeepsIt) {
  model::AudioEncoder fused = randomised_encoder();
  model::AudioEncoder reference = randomised_encoder();
  for (auto* encoder : {&fused, &reference}) {
    (*encoder)->train();
    for (auto& m : (*encoder)->modules(false))
      if (auto* bn = m->as<torch::nn::BatchNorm1dImpl>()) {
        bn->options.momentum(c10::nullopt);
        bn->reset_running_stats();
      }
  }
  torch::NoGradGuard no_grad;
  for (int64_t begin : {0, 2}) {
    fused(wav_.slice(0, begin, begin + 2));
    layer_by_layer(reference, wav_.slice(0, begin, begin + 2));
  }
  expect_same_statistics(fused, reference);
}

// A float64 encoder (float64 training) runs the front end's layers through
// libtorch: the fused float32 encoder's results to float32 rounding, the
// gradients and running statistics included.
TEST_F(AudioFrontEnd, Float64EncoderMatchesTheFusedOne) {
  model::AudioEncoder fused = randomised_encoder();
  model::AudioEncoder doubled = randomised_encoder();
  doubled->to(torch::kDouble);
  fused->train();
  doubled->train();
  const torch::Tensor out = fused(wav_);
  const torch::Tensor out64 = doubled(wav_.to(torch::kDouble));
  ASSERT_EQ(out64.scalar_type(), torch::kDouble);
  EXPECT_LT(relative_difference(out.to(torch::kDouble), out64), 1e-4);
  (out * upstream_).sum().backward();
  (out64 * upstream_.to(torch::kDouble)).sum().backward();
  expect_same_gradients(fused, doubled, 1e-3);
  expect_same_statistics(fused, doubled);
}

TEST_F(AudioFrontEnd, RefusesAnythingButABatchOfFloat32Waveforms) {
  model::AudioEncoder encoder;
  for (const torch::Tensor& bad : {torch::zeros({1, 100}, torch::kDouble), torch::zeros({100})}) {
    try {
      encoder(bad);
      ADD_FAILURE() << bad.sizes() << " " << bad.dtype() << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("float32 waveform"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace c2g2
