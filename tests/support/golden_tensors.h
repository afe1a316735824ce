// Torch-side helpers for conformance tests against ../shared/golden.
#pragma once

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>
#include <string>
#include <vector>

#include "io/safetensors.h"
#include "model/state_dict.h"

namespace c2g2::test {

inline torch::Tensor golden(const SafetensorsFile& file, const std::string& name) {
  return model::tensor_from_view(file.at(name));
}

// noise.0000, noise.0001, ...: every random draw of a recorded run, in order.
inline std::vector<torch::Tensor> recorded_draws(const SafetensorsFile& file) {
  std::vector<torch::Tensor> draws;
  for (int i = 0;; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "noise.%04d", i);
    if (!file.find(name)) break;
    draws.push_back(golden(file, name));
  }
  return draws;
}

// Largest absolute difference, after checking shapes agree.
inline double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  EXPECT_EQ(a.sizes(), b.sizes());
  if (a.sizes() != b.sizes()) return 1e30;
  return (a.to(torch::kFloat64) - b.to(torch::kFloat64)).abs().max().item<double>();
}

// allclose in the numpy sense: |a − b| <= atol + rtol·|b| everywhere.
inline ::testing::AssertionResult all_close(const torch::Tensor& actual, const torch::Tensor& expected,
                                            double atol, double rtol = 0.0) {
  if (actual.sizes() != expected.sizes())
    return ::testing::AssertionFailure() << "shape " << actual.sizes() << " != " << expected.sizes();
  torch::Tensor a = actual.to(torch::kFloat64), e = expected.to(torch::kFloat64);
  torch::Tensor excess = (a - e).abs() - (atol + rtol * e.abs());
  const double worst = excess.max().item<double>();
  if (worst <= 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |diff| " << (a - e).abs().max().item<double>() << " exceeds atol "
                                       << atol << " + rtol " << rtol << " (worst excess " << worst << ")";
}

inline ::testing::AssertionResult equal_ints(const torch::Tensor& actual, const torch::Tensor& expected) {
  if (actual.sizes() != expected.sizes())
    return ::testing::AssertionFailure() << "shape " << actual.sizes() << " != " << expected.sizes();
  const int64_t mismatches = (actual != expected).sum().item<int64_t>();
  if (mismatches == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << mismatches << " of " << actual.numel() << " entries differ";
}

inline ::testing::AssertionResult scalar_rel_close(const torch::Tensor& actual, const torch::Tensor& expected,
                                                   double rtol) {
  const double a = actual.item<double>(), e = expected.item<double>();
  if (std::abs(a - e) <= rtol * std::abs(e)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << e << " (rel " << std::abs(a - e) / std::abs(e) << ")";
}

}  // namespace c2g2::test
