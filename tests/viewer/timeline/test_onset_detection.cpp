// Onset detection through the SDK's public c2g2_detect_onsets, then the
// conversion to timeline frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "timeline/onset_markers.h"

namespace c2g2::viewer {
namespace {

constexpr int kRate = 16000;

// Near-silence with short decaying noise bursts starting at `starts` seconds.
std::vector<float> bursts(double seconds, const std::vector<double>& starts) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  std::vector<float> samples(static_cast<size_t>(seconds * kRate));
  for (float& sample : samples) sample = 1e-4f * noise(generator);
  for (double start : starts) {
    const auto first = static_cast<size_t>(start * kRate);
    for (size_t i = 0; i < static_cast<size_t>(0.12 * kRate) && first + i < samples.size(); ++i) {
      samples[first + i] += 0.8f * std::exp(-static_cast<float>(i) / (0.03f * kRate)) * noise(generator);
    }
  }
  return samples;
}

TEST(OnsetDetection, FindsEachBurstAndMarksItsFrame) {
  const std::vector<double> starts = {0.5, 1.3, 2.2};
  const std::vector<double> onsets = detect_onset_seconds(bursts(3.0, starts), kRate);
  ASSERT_FALSE(onsets.empty());
  EXPECT_TRUE(std::is_sorted(onsets.begin(), onsets.end()));
  const std::vector<int64_t> frames = onset_frames(onsets, 15.0, 45);
  for (double start : starts) {
    const auto nearest = std::min_element(onsets.begin(), onsets.end(), [start](double a, double b) {
      return std::fabs(a - start) < std::fabs(b - start);
    });
    EXPECT_NEAR(*nearest, start, 0.1) << "burst at " << start;
    const auto frame = static_cast<int64_t>(std::floor(start * 15.0));
    const bool marked = std::any_of(frames.begin(), frames.end(),
                                    [frame](int64_t f) { return std::llabs(f - frame) <= 2; });
    EXPECT_TRUE(marked) << "no marker near frame " << frame;
  }
  for (double onset : onsets) {
    const bool near_a_burst =
        std::any_of(starts.begin(), starts.end(), [onset](double start) { return std::fabs(onset - start) < 0.15; });
    EXPECT_TRUE(near_a_burst) << "onset at " << onset << " s in silence";
  }
}

TEST(OnsetDetection, ASampleRateTheSdkRejectsThrowsItsMessage) {
  try {
    detect_onset_seconds(bursts(1.0, {0.5}), 4000);
    FAIL() << "a 4 kHz sample rate was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("onset detection: "), std::string::npos);
    EXPECT_GT(std::string(error.what()).size(), std::string("onset detection: ").size()) << error.what();
  }
}

}  // namespace
}  // namespace c2g2::viewer
