// The transformer block's residual dropout (recipe noise_predictor_dropout):
// it acts in training mode only, so sampling is the official computation.
#include <gtest/gtest.h>

#include "model/layers.h"

namespace c2g2::model {
namespace {

TEST(TransformerDropout, ActsInTrainingModeOnly) {
  torch::manual_seed(3);
  TransformerBlock block(16, 2);
  const torch::Tensor x = torch::randn({4, 34, 16});
  torch::NoGradGuard no_grad;
  block->eval();
  const torch::Tensor plain = block->forward(x);

  block->residual_dropout = 0.5;
  EXPECT_TRUE(torch::equal(block->forward(x), plain)) << "evaluation mode ignores the dropout";

  block->train();
  const torch::Tensor first = block->forward(x);
  const torch::Tensor second = block->forward(x);
  EXPECT_FALSE(torch::allclose(first, plain)) << "training mode drops part of the branches";
  EXPECT_FALSE(torch::allclose(first, second)) << "a fresh mask per call";
  // Dropout rescales what it keeps, so the mean output stays near the plain one.
  EXPECT_LT((first - plain).mean().abs().item<double>(), 0.1);

  block->residual_dropout = 0.0;
  EXPECT_TRUE(torch::equal(block->forward(x), plain)) << "0 is the official block, in training too";
}

}  // namespace
}  // namespace c2g2::model
