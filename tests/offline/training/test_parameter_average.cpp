// The recipe's ema_decay: the average follows its formula, swaps in and out
// exactly, and survives a checkpoint.
#include <gtest/gtest.h>

#include <sstream>

#include "training/parameter_average.h"

namespace c2g2 {
namespace {

TEST(ParameterAverage, FollowsTheWarmedUpDecay) {
  EXPECT_DOUBLE_EQ(ParameterAverage::effective_decay(0.999, 0), 0.1);
  EXPECT_DOUBLE_EQ(ParameterAverage::effective_decay(0.999, 90), 91.0 / 100.0);
  EXPECT_DOUBLE_EQ(ParameterAverage::effective_decay(0.5, 90), 0.5);

  torch::Tensor w = torch::zeros({3});
  ParameterAverage average({w}, 0.5);
  double expected = 0.0;
  for (int64_t step = 0; step < 4; ++step) {
    w.fill_(static_cast<double>(step + 1));  // what the optimiser left
    average.update(step);
    const double d = ParameterAverage::effective_decay(0.5, step);
    expected = d * expected + (1.0 - d) * static_cast<double>(step + 1);
  }
  average.swap();
  EXPECT_NEAR(w[0].item<double>(), expected, 1e-6);
  EXPECT_NE(w[1].item<double>(), 4.0);
  average.swap();
  EXPECT_EQ(w[2].item<double>(), 4.0) << "swapping twice restores the live weights";
}

TEST(ParameterAverage, RoundTripsThroughACheckpoint) {
  torch::Tensor a = torch::randn({2, 3}), b = torch::randn({4});
  ParameterAverage saved({a, b}, 0.9);
  a.add_(1.0);
  saved.update(100);
  torch::serialize::OutputArchive out;
  saved.save(out);
  std::ostringstream bytes;
  out.save_to(bytes);

  torch::Tensor a2 = torch::zeros({2, 3}), b2 = torch::zeros({4});
  ParameterAverage loaded({a2, b2}, 0.9);
  torch::serialize::InputArchive in;
  std::istringstream read(bytes.str());
  in.load_from(read);
  loaded.load(in);
  loaded.swap();
  saved.swap();
  EXPECT_TRUE(torch::equal(a2, a));
  EXPECT_TRUE(torch::equal(b2, b));

  torch::Tensor wrong = torch::zeros({5});
  ParameterAverage mismatched({wrong, b2}, 0.9);
  std::istringstream again(bytes.str());
  torch::serialize::InputArchive in2;
  in2.load_from(again);
  EXPECT_THROW(mismatched.load(in2), c10::Error);
}

}  // namespace
}  // namespace c2g2
