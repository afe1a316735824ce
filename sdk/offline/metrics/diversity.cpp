#include "metrics/diversity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "core/error.h"

namespace c2g2::metrics {
namespace {

// Uniform in [0, n) by rejection: std::uniform_int_distribution is not the
// same on every standard library, mt19937_64's raw output is.
uint64_t uniform_below(std::mt19937_64& gen, uint64_t n) {
  constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
  const uint64_t unbiased_end = kMax - kMax % n;  // a multiple of n
  uint64_t x = gen();
  while (x >= unbiased_end) x = gen();
  return x % n;
}

void check_features(const float* features, int64_t rows, int64_t dims, const char* who) {
  if (dims < 1) fail(ErrorCode::kInvalidArgument, std::string(who) + ": dims must be positive, got " + std::to_string(dims));
  for (int64_t i = 0; i < rows * dims; ++i)
    if (!std::isfinite(features[i]))
      fail(ErrorCode::kInvalidArgument, std::string(who) + ": feature " + std::to_string(i % dims) + " of sample " +
                                            std::to_string(i / dims) + " is not finite");
}

// Σ_f |a_f − b_f|, accumulated in float64.
double l1_distance(const float* a, const float* b, int64_t dims) {
  double sum = 0.0;
  for (int64_t f = 0; f < dims; ++f) sum += std::fabs(double(a[f]) - double(b[f]));
  return sum;
}

}  // namespace

std::vector<int64_t> official_diversity_batch_order(int64_t batches, uint64_t seed) {
  if (batches < 1)
    fail(ErrorCode::kInvalidArgument, "official_diversity_batch_order: need at least one batch, got " +
                                          std::to_string(batches));
  std::vector<int64_t> order(static_cast<size_t>(batches));
  std::iota(order.begin(), order.end(), int64_t(0));
  std::mt19937_64 gen(seed);
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[uniform_below(gen, i + 1)]);
  return order;
}

double official_diversity(const float* features, int64_t rows, int64_t dims, int64_t batch_size, uint64_t seed) {
  if (batch_size < 1)
    fail(ErrorCode::kInvalidArgument, "official_diversity: batch size must be positive, got " + std::to_string(batch_size));
  if (rows < batch_size)
    fail(ErrorCode::kInvalidArgument, "official_diversity: " + std::to_string(rows) +
                                          " samples do not fill one batch of " + std::to_string(batch_size));
  check_features(features, rows, dims, "official_diversity");
  const int64_t batches = std::min(rows / batch_size, kOfficialDiversityMaxBatches);
  const std::vector<int64_t> order = official_diversity_batch_order(batches, seed);
  double sum = 0.0;
  for (int64_t b = 0; b < batches; ++b) {
    if (order[size_t(b)] == b) continue;  // paired with itself: zero distances
    for (int64_t i = 0; i < batch_size; ++i)
      sum += l1_distance(features + (b * batch_size + i) * dims, features + (order[size_t(b)] * batch_size + i) * dims,
                         dims);
  }
  return sum / double(batches * batch_size);
}

std::vector<std::pair<int64_t, int64_t>> paper_diversity_pairs(int64_t rows, int64_t pairs, uint64_t seed) {
  if (rows < 2)
    fail(ErrorCode::kInvalidArgument, "paper_diversity: need at least 2 samples to pair, got " + std::to_string(rows));
  if (pairs < 1) fail(ErrorCode::kInvalidArgument, "paper_diversity: pairs must be positive, got " + std::to_string(pairs));
  const int64_t count = std::min(pairs, rows / 2);
  std::vector<int64_t> index(static_cast<size_t>(rows));
  std::iota(index.begin(), index.end(), int64_t(0));
  std::mt19937_64 gen(seed);
  // The first 2·count positions of a partial Fisher–Yates shuffle.
  for (size_t i = 0; i < size_t(2 * count); ++i)
    std::swap(index[i], index[i + uniform_below(gen, index.size() - i)]);
  std::vector<std::pair<int64_t, int64_t>> result(static_cast<size_t>(count));
  for (size_t p = 0; p < result.size(); ++p) result[p] = {index[2 * p], index[2 * p + 1]};
  return result;
}

double paper_diversity(const float* features, int64_t rows, int64_t dims, uint64_t seed, int64_t pairs) {
  const std::vector<std::pair<int64_t, int64_t>> chosen = paper_diversity_pairs(rows, pairs, seed);
  check_features(features, rows, dims, "paper_diversity");
  double sum = 0.0;
  for (const auto& [a, b] : chosen) sum += l1_distance(features + a * dims, features + b * dims, dims);
  return sum / double(chosen.size());
}

}  // namespace c2g2::metrics
