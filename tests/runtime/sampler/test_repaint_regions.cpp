// Which frames a run regenerates (around pins, inside an in-between's
// interval) and which 34-frame windows (starting every 30 frames) that makes
// it sample again.
#include <gtest/gtest.h>

#include "sampler/repaint_regions.h"

namespace c2g2::sampler {
namespace {

std::vector<int64_t> marked(const std::vector<bool>& frames) {
  std::vector<int64_t> out;
  for (size_t f = 0; f < frames.size(); ++f)
    if (frames[f]) out.push_back(static_cast<int64_t>(f));
  return out;
}

std::vector<int64_t> range(int64_t begin, int64_t end, int64_t skip = -1) {
  std::vector<int64_t> out;
  for (int64_t f = begin; f < end; ++f)
    if (f != skip) out.push_back(f);
  return out;
}

KeyframePin pin(int64_t frame) { return {frame, {}}; }

TEST(PinRegions, CoverTheRadiusOnEachSideButNotThePinnedFrame) {
  EXPECT_EQ(marked(pin_regions({pin(20)}, 3, 94)), (std::vector<int64_t>{17, 18, 19, 21, 22, 23}));
  EXPECT_TRUE(marked(pin_regions({}, 8, 64)).empty());
}

TEST(PinRegions, StopAtTheTakesEnds) {
  EXPECT_EQ(marked(pin_regions({pin(1)}, 4, 64)), (std::vector<int64_t>{0, 2, 3, 4, 5}));
  EXPECT_EQ(marked(pin_regions({pin(63)}, 2, 64)), (std::vector<int64_t>{61, 62}));
}

TEST(PinRegions, OverlappingRegionsMergeAndEveryPinnedFrameStaysKnown) {
  // Pin 12 lies inside pin 10's region: it is known all the same.
  const std::vector<int64_t> frames = marked(pin_regions({pin(10), pin(12)}, 3, 64));
  EXPECT_EQ(frames, (std::vector<int64_t>{7, 8, 9, 11, 13, 14, 15}));
}

TEST(IntervalRegion, IsTheIntervalWithoutItsPins) {
  EXPECT_EQ(marked(interval_region(40, 50, {}, 94)), range(40, 50));
  EXPECT_EQ(marked(interval_region(40, 50, {pin(45)}, 94)), range(40, 50, 45));
  EXPECT_EQ(marked(interval_region(60, 200, {}, 94)), range(60, 94));  // clipped to the take
}

TEST(PinsWithin, KeepsOnlyThePinsInsideTheInterval) {
  const std::vector<KeyframePin> pins = pins_within({pin(5), pin(40), pin(49), pin(50)}, 40, 50);
  ASSERT_EQ(pins.size(), 2u);
  EXPECT_EQ(pins[0].frame, 40);
  EXPECT_EQ(pins[1].frame, 49);
}

TEST(WindowsToRepaint, AreTheWindowsHoldingARegeneratedFrame) {
  const int64_t frames = 124;  // 4 windows: 0-33, 30-63, 60-93, 90-123
  auto windows = [&](int64_t begin, int64_t end) {
    return windows_to_repaint(interval_region(begin, end, {}, frames), 4);
  };
  EXPECT_EQ(windows(40, 70), (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(windows(31, 33), (std::vector<int64_t>{0, 1}));  // the overlap belongs to two windows
  EXPECT_EQ(windows(0, 5), (std::vector<int64_t>{0}));
  EXPECT_EQ(windows(34, 60), (std::vector<int64_t>{1}));
  EXPECT_EQ(windows(123, 124), (std::vector<int64_t>{3}));
  EXPECT_TRUE(windows_to_repaint(std::vector<bool>(frames, false), 4).empty());
  // A pin's region reaches into the next window only across the overlap.
  EXPECT_EQ(windows_to_repaint(pin_regions({pin(25)}, 5, frames), 4), (std::vector<int64_t>{0, 1}));
  EXPECT_EQ(windows_to_repaint(pin_regions({pin(20)}, 5, frames), 4), (std::vector<int64_t>{0}));
}

}  // namespace
}  // namespace c2g2::sampler
