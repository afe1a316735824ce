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
  EXPECT_EQ(ruler_step_candidates(15.0), expected);
}

TEST(RulerTicks, CandidatesAtAFractionalRateAscend) {
  const std::vector<int64_t> steps = ruler_step_candidates(29.97);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), 1);
  for (size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
  EXPECT_EQ(std::count(steps.begin(), steps.end(), 30), 1);  // one second rounds to 30 frames
  EXPECT_THROW(ruler_step_candidates(0.0), std::runtime_error);
  EXPECT_THROW(ruler_step_candidates(std::nan("")), std::runtime_error);
}

TEST(RulerTicks, SpacingIsTheFinestThatKeepsLabelsApart) {
  const double min_major = 64.0;
  const double min_minor = 8.0;
  const std::vector<int64_t> steps = ruler_step_candidates(15.0);
  for (double ppf = TimelineView::kMinPixelsPerFrame; ppf <= TimelineView::kMaxPixelsPerFrame; ppf *= 1.37) {
    const RulerSpacing spacing = choose_ruler_spacing(ppf, 15.0, min_major, min_minor);
    const auto major = std::find(steps.begin(), steps.end(), spacing.major_frames);
    ASSERT_NE(major, steps.end()) << ppf;
    if (major != steps.end() - 1) {
      EXPECT_GE(spacing.major_frames * ppf, min_major) << ppf;
    }
    if (major != steps.begin()) {
      EXPECT_LT(*(major - 1) * ppf, min_major) << ppf;
    }
    EXPECT_EQ(spacing.major_frames % spacing.minor_frames, 0) << ppf;
    if (spacing.minor_frames != spacing.major_frames) {
      EXPECT_GE(spacing.minor_frames * ppf, min_minor) << ppf;
    }
  }
}

TEST(RulerTicks, EightPixelsPerFrameGivesSecondsWithFrameTicks) {
  const RulerSpacing spacing = choose_ruler_spacing(8.0, 15.0, 64.0, 8.0);
  EXPECT_EQ(spacing.major_frames, 15);  // 5 frames are 40 px, under 64
  EXPECT_EQ(spacing.minor_frames, 1);
}

TEST(RulerTicks, VisibleTicksCoverTheViewInOrder) {
  TimelineView view;
  view.set_viewport(800.0, 1000);
  view.set_zoom_about(0.0, 8.0);
  view.set_first_frame(10.0);  // frames 10 .. 110 visible
  const RulerSpacing spacing{15, 5};
  const std::vector<RulerTick> ticks = visible_ruler_ticks(view, spacing, 15.0);
  ASSERT_FALSE(ticks.empty());
  EXPECT_EQ(ticks.front().frame, 10);
  EXPECT_EQ(ticks.back().frame, 110);
  EXPECT_EQ(ticks.size(), 21u);
  for (const RulerTick& tick : ticks) {
    EXPECT_EQ(tick.frame % 5, 0);
    EXPECT_EQ(tick.major, tick.frame % 15 == 0) << tick.frame;
    EXPECT_EQ(tick.whole_second, tick.frame % 15 == 0) << tick.frame;
  }
  EXPECT_THROW(visible_ruler_ticks(view, RulerSpacing{15, 4}, 15.0), std::runtime_error);
}

TEST(RulerTicks, TicksStopAtTheLastFrame) {
  TimelineView view;
  view.set_viewport(800.0, 40);
  view.set_zoom_about(0.0, 2.0);  // 400 frames of room, 40 frames of timeline
  const std::vector<RulerTick> ticks = visible_ruler_ticks(view, RulerSpacing{15, 15}, 15.0);
  ASSERT_EQ(ticks.size(), 3u);
  EXPECT_EQ(ticks.back().frame, 30);
}

TEST(RulerTicks, SecondsLabels) {
  EXPECT_EQ(format_ruler_seconds(0), "0s");
  EXPECT_EQ(format_ruler_seconds(7), "7s");
  EXPECT_EQ(format_ruler_seconds(65), "1:05");
  EXPECT_EQ(format_ruler_seconds(3725), "1:02:05");
}

}  // namespace
}  // namespace c2g2::viewer
