#include "timeline/timeline_scrollbar.h"

#include <gtest/gtest.h>

namespace c2g2::viewer {
namespace {

TimelineView viewOf(double width, int64_t frames, double pixelsPerFrame) {
  TimelineView view;
  view.setViewport(width, frames);
  view.setZoomAbout(0.0, pixelsPerFrame);
  return view;
}

TEST(TimelineScrollbar, AllVisibleFillsTheTrack) {
  const TimelineView view = viewOf(400.0, 100, 2.0);
  const ScrollbarThumb thumb = scrollbarThumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.left, 0.0);
  EXPECT_DOUBLE_EQ(thumb.width, 400.0);
  EXPECT_DOUBLE_EQ(firstFrameForThumb(view, 400.0, 16.0, 100.0), 0.0);
}

TEST(TimelineScrollbar, ThumbFollowsTheScroll) {
  TimelineView view = viewOf(400.0, 400, 2.0);  // 200 of 400 frames visible
  ScrollbarThumb thumb = scrollbarThumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.width, 200.0);
  EXPECT_DOUBLE_EQ(thumb.left, 0.0);
  view.setFirstFrame(200.0);
  thumb = scrollbarThumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.left, 200.0);
  for (double left : {0.0, 37.0, 120.0, 200.0}) {
    view.setFirstFrame(firstFrameForThumb(view, 400.0, 16.0, left));
    EXPECT_NEAR(scrollbarThumb(view, 400.0, 16.0).left, left, 1e-9);
  }
  EXPECT_DOUBLE_EQ(firstFrameForThumb(view, 400.0, 16.0, -50.0), 0.0);
  EXPECT_DOUBLE_EQ(firstFrameForThumb(view, 400.0, 16.0, 999.0), 200.0);
}

TEST(TimelineScrollbar, ThumbKeepsItsMinimumWidth) {
  const TimelineView view = viewOf(400.0, 100000, 1.0);
  const ScrollbarThumb thumb = scrollbarThumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.width, 16.0);
}

}  // namespace
}  // namespace c2g2::viewer
