#include "timeline/waveform_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace c2g2::viewer {
namespace {

std::vector<float> noise(size_t count, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> amplitude(-1.0f, 1.0f);
  std::vector<float> samples(count);
  for (float& sample : samples) sample = amplitude(generator);
  return samples;
}

SampleRange brute_force(const std::vector<float>& samples, int64_t begin, int64_t end) {
  begin = std::max<int64_t>(begin, 0);
  end = std::min<int64_t>(end, static_cast<int64_t>(samples.size()));
  if (begin >= end) return {};
  SampleRange range{samples[begin], samples[begin]};
  for (int64_t i = begin; i < end; ++i) {
    range.min = std::min(range.min, samples[i]);
    range.max = std::max(range.max, samples[i]);
  }
  return range;
}

void expect_range(const SampleRange& actual, const SampleRange& expected, const std::string& where) {
  EXPECT_EQ(actual.min, expected.min) << where;
  EXPECT_EQ(actual.max, expected.max) << where;
}

constexpr size_t kOddLength = 10007;  // not a multiple of any bucket size

TEST(WaveformSummary, PyramidLevelsHalveUpToOneBucket) {
  const std::vector<float> samples = noise(kOddLength, 1);
  const WaveformSummary summary(samples, 16000);
  ASSERT_GT(summary.level_count(), 1);
  EXPECT_EQ(summary.bucket_count(0), static_cast<int64_t>((kOddLength + 15) / 16));
  for (int level = 1; level < summary.level_count(); ++level) {
    EXPECT_EQ(summary.bucket_count(level), (summary.bucket_count(level - 1) + 1) / 2) << level;
    EXPECT_EQ(WaveformSummary::bucket_samples(level), 2 * WaveformSummary::bucket_samples(level - 1));
  }
  EXPECT_EQ(summary.bucket_count(summary.level_count() - 1), 1);
  EXPECT_GT(summary.bucket_count(summary.level_count() - 2), 1);
}

TEST(WaveformSummary, EveryBucketHoldsTheMinMaxOfItsSamples) {
  const std::vector<float> samples = noise(kOddLength, 2);
  const WaveformSummary summary(samples, 16000);
  for (int level = 0; level < summary.level_count(); ++level) {
    const int64_t size = WaveformSummary::bucket_samples(level);
    for (int64_t b = 0; b < summary.bucket_count(level); ++b) {
      expect_range(summary.bucket(level, b), brute_force(samples, b * size, (b + 1) * size),
                   "level " + std::to_string(level) + " bucket " + std::to_string(b));
    }
  }
}

TEST(WaveformSummary, ExactRangeMatchesBruteForce) {
  const std::vector<float> samples = noise(kOddLength, 3);
  const WaveformSummary summary(samples, 16000);
  const auto n = static_cast<int64_t>(kOddLength);
  std::vector<std::pair<int64_t, int64_t>> ranges = {
      {0, n}, {0, 1}, {n - 1, n}, {15, 17}, {16, 32}, {5, 4000}, {-100, 50}, {n - 30, n + 500}, {17, 17}};
  std::mt19937 generator(4);
  std::uniform_int_distribution<int64_t> position(0, n);
  for (int i = 0; i < 2000; ++i) {
    int64_t a = position(generator);
    int64_t b = position(generator);
    if (a > b) std::swap(a, b);
    ranges.emplace_back(a, b);
  }
  for (const auto& [begin, end] : ranges) {
    expect_range(summary.exact_range(begin, end), brute_force(samples, begin, end),
                 "[" + std::to_string(begin) + ", " + std::to_string(end) + ")");
  }
}

TEST(WaveformSummary, ColumnRangeIsTheOverlappingBucketsOfTheChosenLevel) {
  const std::vector<float> samples = noise(kOddLength, 5);
  const WaveformSummary summary(samples, 16000);
  const auto n = static_cast<int64_t>(kOddLength);
  std::mt19937 generator(6);
  std::uniform_int_distribution<int64_t> position(0, n - 1);
  std::uniform_int_distribution<int> log_span(0, 14);
  for (int i = 0; i < 3000; ++i) {
    const int64_t begin = position(generator);
    const int64_t end = begin + (int64_t{1} << log_span(generator)) + position(generator) % 7;
    const std::string where = "[" + std::to_string(begin) + ", " + std::to_string(end) + ")";
    const int level = summary.level_for_span(end - begin);
    const SampleRange column = summary.column_range(begin, end);
    const SampleRange exact = brute_force(samples, begin, end);
    EXPECT_LE(column.min, exact.min) << where;
    EXPECT_GE(column.max, exact.max) << where;
    if (level < 0) {
      EXPECT_LT(end - begin, WaveformSummary::kBaseBucketSamples) << where;
      expect_range(column, exact, where);
      continue;
    }
    const int64_t size = WaveformSummary::bucket_samples(level);
    EXPECT_LE(size, end - begin) << where;
    if (level + 1 < summary.level_count()) {
      EXPECT_GT(WaveformSummary::bucket_samples(level + 1), end - begin) << where;
    }
    const int64_t aligned_end = (end + size - 1) / size * size;
    expect_range(column, brute_force(samples, begin / size * size, aligned_end), where);
  }
}

TEST(WaveformSummary, BucketAlignedColumnsAreExact) {
  const std::vector<float> samples = noise(kOddLength, 7);
  const WaveformSummary summary(samples, 16000);
  for (int64_t size : {16, 64, 256}) {
    for (int64_t begin = 0; begin < static_cast<int64_t>(kOddLength); begin += size) {
      expect_range(summary.column_range(begin, begin + size), brute_force(samples, begin, begin + size),
                   std::to_string(begin));
    }
  }
}

TEST(WaveformSummary, EmptyAndOutOfRange) {
  const WaveformSummary none;
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.level_count(), 0);
  expect_range(none.exact_range(0, 100), {}, "empty");
  expect_range(none.column_range(0, 100), {}, "empty");
  EXPECT_DOUBLE_EQ(none.duration_seconds(), 0.0);

  const WaveformSummary summary(noise(100, 8), 16000);
  expect_range(summary.exact_range(200, 300), {}, "past the end");
  expect_range(summary.column_range(-50, -10), {}, "before the start");
  EXPECT_DOUBLE_EQ(summary.duration_seconds(), 100.0 / 16000.0);
}

TEST(WaveformSummary, BadInputIsNamed) {
  std::vector<float> samples = noise(50, 9);
  samples[17] = std::nanf("");
  try {
    WaveformSummary summary(samples, 16000);
    FAIL() << "a NaN sample was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("sample 17 of 50"), std::string::npos) << error.what();
  }
  EXPECT_THROW(WaveformSummary(noise(10, 1), 0), std::runtime_error);
  EXPECT_THROW(WaveformSummary(noise(10, 1), 5000000), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer
