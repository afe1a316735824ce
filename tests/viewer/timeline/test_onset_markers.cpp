#include "timeline/onset_markers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace c2g2::viewer {
namespace {

TEST(OnsetMarkers, OnsetsLandOnTheFrameShowingThem) {
  const std::vector<int64_t> frames = onset_frames({1.0, 0.0, 0.2, 1.0 + 1e-12, 0.27, 2.5, -0.1, 100.0}, 15.0, 30);
  // 0 s -> 0; 0.2 s -> 3; 0.27 s = 4.05 frames -> 4; 1 s -> 15 (once);
  // 2.5 s = frame 37 and the negative time fall outside the 30 frames.
  EXPECT_EQ(frames, (std::vector<int64_t>{0, 3, 4, 15}));
}

TEST(OnsetMarkers, FrameStartsMapToTheirOwnFrame) {
  std::vector<double> seconds;
  for (int k = 0; k < 200; ++k) seconds.push_back(k / 15.0);
  const std::vector<int64_t> frames = onset_frames(seconds, 15.0, 200);
  ASSERT_EQ(frames.size(), 200u);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(frames[k], k);
}

TEST(OnsetMarkers, BadInputThrows) {
  EXPECT_THROW(onset_frames({0.5, std::nan("")}, 15.0, 30), std::runtime_error);
  EXPECT_THROW(onset_frames({0.5}, 0.0, 30), std::runtime_error);
  EXPECT_TRUE(onset_frames({}, 15.0, 30).empty());
}

}  // namespace
}  // namespace c2g2::viewer
