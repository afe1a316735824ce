// Reading ../golden/bc (README there) for the Beat Consistency tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/safetensors.h"

namespace c2g2::test {

inline SafetensorsFile open_bc_golden(const std::string& golden_root, const std::string& file) {
  return SafetensorsFile::open(golden_root + "/bc/" + file + ".safetensors");
}

// An F64 tensor, copied out (SafetensorsFile::floats reads F32 only).
inline std::vector<double> golden_doubles(const SafetensorsFile& file, const std::string& name) {
  const TensorView& view = file.at(name);
  EXPECT_EQ(view.dtype, DType::kF64) << name;
  std::vector<double> values(static_cast<size_t>(view.numel()));
  if (view.dtype == DType::kF64 && !values.empty()) std::memcpy(values.data(), view.data, values.size() * sizeof(double));
  return values;
}

// |actual − expected| ≤ rtol·|expected|.
inline ::testing::AssertionResult relatively_close(double actual, double expected, double rtol) {
  if (std::abs(actual - expected) <= rtol * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual << " vs " << expected << ": relative error "
                                       << std::abs(actual - expected) / std::abs(expected);
}

inline double golden_scalar(const SafetensorsFile& file, const std::string& name) {
  const std::vector<double> v = golden_doubles(file, name);
  EXPECT_EQ(v.size(), 1u) << name;
  return v.empty() ? std::nan("") : v[0];
}

// Largest |actual − expected|, after checking the sizes agree.
template <typename A, typename E>
double max_abs_error(const std::vector<A>& actual, const std::vector<E>& expected) {
  EXPECT_EQ(actual.size(), expected.size());
  if (actual.size() != expected.size()) return INFINITY;
  double worst = 0;
  for (size_t i = 0; i < actual.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(actual[i]) - static_cast<double>(expected[i])));
  return worst;
}

// Largest |actual − expected| / |expected| (expected nonzero entries only).
inline double max_rel_error(const std::vector<double>& actual, const std::vector<double>& expected) {
  EXPECT_EQ(actual.size(), expected.size());
  if (actual.size() != expected.size()) return INFINITY;
  double worst = 0;
  for (size_t i = 0; i < actual.size(); ++i)
    if (expected[i] != 0) worst = std::max(worst, std::abs(actual[i] - expected[i]) / std::abs(expected[i]));
  return worst;
}

// Entries that differ in any bit (−1 when the sizes differ).
template <typename T>
long count_inexact(const std::vector<T>& actual, const std::vector<T>& expected) {
  if (actual.size() != expected.size()) return -1;
  long differ = 0;
  for (size_t i = 0; i < actual.size(); ++i) differ += !(actual[i] == expected[i]);
  return differ;
}

}  // namespace c2g2::test
