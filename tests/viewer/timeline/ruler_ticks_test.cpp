#include "timeline/ruler_ticks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace c2g2::viewer {
namespace {

TEST(RulerTicks, CandidatesAtFifteenFpsLineUpWithSeconds) {
  // Divisors of 15 below a second, then 1, 2, 5, 10, 15, 30 s, 1, 2, 5, 10,
  // 15, 30 min, 1 h in frames.
  const std::vector<int64_t> expected = {1,   3,   5,   15,   30,   75,    150,   225,
                                         450, 900, 1800, 4500, 9000, 13500, 27000, 54000};
  EXPECT_EQ(rulerStepCandidates(15.0), expected);
}

TEST(RulerTicks, CandidatesAtAFractionalRateAscend) {
  const std::vector<int64_t> steps = rulerStepCandidates(29.97);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), 1);
  for (size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
  EXPECT_EQ(std::count(steps.begin(), steps.end(), 30), 1);  // one second rounds to 30 frames
  EXPECT_THROW(rulerStepCandidates(0.0), std::runtime_error);
  EXPECT_THROW(rulerStepCandidates(std::nan("")), std::runtime_error);
}

TEST(RulerTicks, SpacingIsTheFinestThatKeepsLabelsApart) {
  const double minMajor = 64.0;
  const double minMinor = 8.0;
  const std::vector<int64_t> steps = rulerStepCandidates(15.0);
  for (double ppf = TimelineView::kMinPixelsPerFrame; ppf <= TimelineView::kMaxPixelsPerFrame; ppf *= 1.37) {
    const RulerSpacing spacing = chooseRulerSpacing(ppf, 15.0, minMajor, minMinor);
    const auto major = std::find(steps.begin(), steps.end(), spacing.majorFrames);
    ASSERT_NE(major, steps.end()) << ppf;
    if (major != steps.end() - 1) EXPECT_GE(spacing.majorFrames * ppf, minMajor) << ppf;
    if (major != steps.begin()) EXPECT_LT(*(major - 1) * ppf, minMajor) << ppf;
    EXPECT_EQ(spacing.majorFrames % spacing.minorFrames, 0) << ppf;
    if (spacing.minorFrames != spacing.majorFrames) EXPECT_GE(spacing.minorFrames * ppf, minMinor) << ppf;
  }
}

TEST(RulerTicks, EightPixelsPerFrameGivesSecondsWithFrameTicks) {
  const RulerSpacing spacing = chooseRulerSpacing(8.0, 15.0, 64.0, 8.0);
  EXPECT_EQ(spacing.majorFrames, 15);  // 5 frames are 40 px, under 64
  EXPECT_EQ(spacing.minorFrames, 1);
}

TEST(RulerTicks, VisibleTicksCoverTheViewInOrder) {
  TimelineView view;
  view.setViewport(800.0, 1000);
  view.setZoomAbout(0.0, 8.0);
  view.setFirstFrame(10.0);  // frames 10 .. 110 visible
  const RulerSpacing spacing{15, 5};
  const std::vector<RulerTick> ticks = visibleRulerTicks(view, spacing, 15.0);
  ASSERT_FALSE(ticks.empty());
  EXPECT_EQ(ticks.front().frame, 10);
  EXPECT_EQ(ticks.back().frame, 110);
  EXPECT_EQ(ticks.size(), 21u);
  for (const RulerTick& tick : ticks) {
    EXPECT_EQ(tick.frame % 5, 0);
    EXPECT_EQ(tick.major, tick.frame % 15 == 0) << tick.frame;
    EXPECT_EQ(tick.wholeSecond, tick.frame % 15 == 0) << tick.frame;
  }
  EXPECT_THROW(visibleRulerTicks(view, RulerSpacing{15, 4}, 15.0), std::runtime_error);
}

TEST(RulerTicks, TicksStopAtTheLastFrame) {
  TimelineView view;
  view.setViewport(800.0, 40);
  view.setZoomAbout(0.0, 2.0);  // 400 frames of room, 40 frames of timeline
  const std::vector<RulerTick> ticks = visibleRulerTicks(view, RulerSpacing{15, 15}, 15.0);
  ASSERT_EQ(ticks.size(), 3u);
  EXPECT_EQ(ticks.back().frame, 30);
}

TEST(RulerTicks, SecondsLabels) {
  EXPECT_EQ(formatRulerSeconds(0), "0s");
  EXPECT_EQ(formatRulerSeconds(7), "7s");
  EXPECT_EQ(formatRulerSeconds(65), "1:05");
  EXPECT_EQ(formatRulerSeconds(3725), "1:02:05");
}

}  // namespace
}  // namespace c2g2::viewer
