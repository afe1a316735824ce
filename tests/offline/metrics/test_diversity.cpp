// Diversity, the official (batch-permutation) and the paper (random pairs)
// variant, on hand-checkable feature sets and against the expected distance
// of independent uniform samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "core/error.h"
#include "metrics/diversity.h"

namespace c2g2::metrics {
namespace {

std::vector<float> uniform_features(size_t rows, size_t dims, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> x(rows * dims);
  for (float& v : x) v = u(rng);
  return x;
}

// The first seed from 0 up whose two-batch order is `swapped` or not.
uint64_t seed_with_two_batch_order(bool swapped) {
  for (uint64_t seed = 0; seed < 100; ++seed)
    if ((official_diversity_batch_order(2, seed)[0] == 1) == swapped) return seed;
  ADD_FAILURE() << "no seed in 0–99 gives that order";
  return 0;
}

TEST(OfficialDiversity, BatchOrderIsAUniformPermutationFixedByTheSeed) {
  for (int64_t n : {1, 2, 5, 50}) {
    const std::vector<int64_t> order = official_diversity_batch_order(n, 42);
    std::vector<int64_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int64_t> identity(static_cast<size_t>(n));
    std::iota(identity.begin(), identity.end(), int64_t(0));
    EXPECT_EQ(sorted, identity) << n;
    EXPECT_EQ(official_diversity_batch_order(n, 42), order) << n;
  }
  EXPECT_NE(official_diversity_batch_order(50, 42), official_diversity_batch_order(50, 43));
  // Over 600 seeds each of the 6 orders of 3 batches comes up about 100 times.
  std::map<std::vector<int64_t>, int> seen;
  for (uint64_t seed = 0; seed < 600; ++seed) ++seen[official_diversity_batch_order(3, seed)];
  EXPECT_EQ(seen.size(), 6u);
  for (const auto& [order, count] : seen) {
    EXPECT_GT(count, 60);
    EXPECT_LT(count, 140);
  }
}

TEST(OfficialDiversity, TwoSwappedBatchesGiveTheirRowwiseMeanL1Distance) {
  // Batches of 2 rows: a = {(0,0,0), (1,2,3)}, b = {(1,1,1), (1,0,5)}.
  const std::vector<float> x = {0, 0, 0, 1, 2, 3, 1, 1, 1, 1, 0, 5};
  // Swapped, every row is paired with the same row of the other batch:
  // |a0 − b0| = 3, |a1 − b1| = 0 + 2 + 2 = 4, each counted twice over 4 rows.
  EXPECT_DOUBLE_EQ(official_diversity(x.data(), 4, 3, 2, seed_with_two_batch_order(true)), 3.5);
  // Each batch paired with itself: nothing but zeros.
  EXPECT_EQ(official_diversity(x.data(), 4, 3, 2, seed_with_two_batch_order(false)), 0.0);
}

TEST(OfficialDiversity, FollowsItsBatchOrder) {
  const size_t batch = 4, batches = 10, dims = 3;
  const std::vector<float> x = uniform_features(batch * batches, dims, 1);
  for (uint64_t seed : {7u, 8u, 9u}) {
    const std::vector<int64_t> order = official_diversity_batch_order(int64_t(batches), seed);
    double sum = 0.0;
    for (size_t row = 0; row < batch * batches; ++row) {
      const size_t partner = size_t(order[row / batch]) * batch + row % batch;
      for (size_t f = 0; f < dims; ++f) sum += std::fabs(double(x[row * dims + f]) - x[partner * dims + f]);
    }
    EXPECT_NEAR(official_diversity(x.data(), int64_t(batch * batches), int64_t(dims), int64_t(batch), seed),
                sum / double(batch * batches), 1e-12)
        << seed;
  }
}

TEST(OfficialDiversity, DropsTheIncompleteBatchAndBatchesAfterThe500th) {
  std::vector<float> x = uniform_features(7, 2, 2);  // batches of 3: rows 0–5, row 6 left over
  const double full = official_diversity(x.data(), 7, 2, 3, 5);
  EXPECT_EQ(official_diversity(x.data(), 6, 2, 3, 5), full);
  x[12] = x[13] = 100.0f;
  EXPECT_EQ(official_diversity(x.data(), 7, 2, 3, 5), full);

  std::vector<float> many = uniform_features(501, 1, 3);  // 501 batches of one row
  const double first500 = official_diversity(many.data(), 500, 1, 1, 5);
  many[500] = 100.0f;
  EXPECT_EQ(official_diversity(many.data(), 501, 1, 1, 5), first500);
}

TEST(PaperDiversity, PairsJoinDistinctSamplesFixedByTheSeed) {
  const auto pairs = paper_diversity_pairs(1000, 500, 7);
  ASSERT_EQ(pairs.size(), 500u);
  std::set<int64_t> used;
  for (const auto& [a, b] : pairs) {
    used.insert(a);
    used.insert(b);
  }
  EXPECT_EQ(used.size(), 1000u);  // every sample exactly once
  EXPECT_EQ(paper_diversity_pairs(1000, 500, 7), pairs);
  EXPECT_NE(paper_diversity_pairs(1000, 500, 8), pairs);

  const auto few = paper_diversity_pairs(11, 500, 7);  // ⌊11/2⌋ pairs of distinct samples
  ASSERT_EQ(few.size(), 5u);
  used.clear();
  for (const auto& [a, b] : few) {
    used.insert(a);
    used.insert(b);
  }
  EXPECT_EQ(used.size(), 10u);
  EXPECT_LT(*used.rbegin(), 11);

  const std::vector<float> two = {0.5f, -1.0f, 2.0f, 1.0f};  // one pair: 1.5 + 2
  EXPECT_DOUBLE_EQ(paper_diversity(two.data(), 2, 2, 3), 3.5);

  const std::vector<float> x = uniform_features(2000, 3, 4);
  double sum = 0.0;
  for (const auto& [a, b] : paper_diversity_pairs(2000, 500, 9))
    for (size_t f = 0; f < 3; ++f) sum += std::fabs(double(x[size_t(a) * 3 + f]) - x[size_t(b) * 3 + f]);
  EXPECT_NEAR(paper_diversity(x.data(), 2000, 3, 9), sum / 500.0, 1e-12);
}

TEST(Diversity, IdenticalFeaturesGiveZeroAndScalingScalesIt) {
  const std::vector<float> same(40 * 3, 0.75f);
  EXPECT_EQ(official_diversity(same.data(), 40, 3, 4, 1), 0.0);
  EXPECT_EQ(paper_diversity(same.data(), 40, 3, 1), 0.0);

  const std::vector<float> x = uniform_features(64, 5, 6);
  for (float k : {2.0f, -3.0f}) {
    std::vector<float> scaled = x;
    for (float& v : scaled) v *= k;
    EXPECT_NEAR(official_diversity(scaled.data(), 64, 5, 8, 2), std::fabs(k) * official_diversity(x.data(), 64, 5, 8, 2),
                1e-6);
    EXPECT_NEAR(paper_diversity(scaled.data(), 64, 5, 2), std::fabs(k) * paper_diversity(x.data(), 64, 5, 2), 1e-6);
  }
}

TEST(Diversity, BothVariantsEstimateTheMeanDistanceOfIndependentSamples) {
  // Independent U(0, 1) features: E|x − y| = 1/3 per feature.
  const size_t rows = 20000, dims = 4;
  const std::vector<float> x = uniform_features(rows, dims, 10);
  const double expected = dims / 3.0;
  // 500 pairs: standard error √(dims/18 / 500) ≈ 0.021.
  EXPECT_NEAR(paper_diversity(x.data(), int64_t(rows), int64_t(dims), 11), expected, 0.1);
  // 500 batches of 40: batches left in place give zeros, the rest ~10 000 pairs.
  const std::vector<int64_t> order = official_diversity_batch_order(500, 12);
  int fixed = 0;
  for (int64_t b = 0; b < 500; ++b) fixed += order[size_t(b)] == b;
  EXPECT_NEAR(official_diversity(x.data(), int64_t(rows), int64_t(dims), 40, 12), expected * (1.0 - fixed / 500.0),
              0.03);
}

TEST(Diversity, RejectsBadInput) {
  std::vector<float> x = uniform_features(10, 2, 13);
  EXPECT_THROW(official_diversity(x.data(), 10, 2, 0, 1), Error);
  EXPECT_THROW(official_diversity(x.data(), 10, 2, 11, 1), Error);  // not one full batch
  EXPECT_THROW(official_diversity(x.data(), 10, 0, 2, 1), Error);
  EXPECT_THROW(paper_diversity(x.data(), 1, 2, 1), Error);
  EXPECT_THROW(paper_diversity(x.data(), 10, 2, 1, 0), Error);
  EXPECT_THROW(official_diversity_batch_order(0, 1), Error);
  x[7] = NAN;
  EXPECT_THROW(official_diversity(x.data(), 10, 2, 5, 1), Error);
  EXPECT_THROW(paper_diversity(x.data(), 10, 2, 1), Error);
}

}  // namespace
}  // namespace c2g2::metrics
