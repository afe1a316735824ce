#include "timeline/timeline_scrollbar.h"

#include <gtest/gtest.h>

namespace c2g2::viewer {
namespace {

TimelineView view_of(double width, int64_t frames, double pixels_per_frame) {
  TimelineView view;
  view.set_viewport(width, frames);
  view.set_zoom_about(0.0, pixels_per_frame);
  return view;
}

TEST(TimelineScrollbar, AllVisibleFillsTheTrack) {
  const TimelineView view = view_of(400.0, 100, 2.0);
  const ScrollbarThumb thumb = scrollbar_thumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.left, 0.0);
  EXPECT_DOUBLE_EQ(thumb.width, 400.0);
  EXPECT_DOUBLE_EQ(first_frame_for_thumb(view, 400.0, 16.0, 100.0), 0.0);
}

TEST(TimelineScrollbar, ThumbFollowsTheScroll) {
  TimelineView view = view_of(400.0, 400, 2.0);  // 200 of 400 frames visible
  ScrollbarThumb thumb = scrollbar_thumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.width, 200.0);
  EXPECT_DOUBLE_EQ(thumb.left, 0.0);
  view.set_first_frame(200.0);
  thumb = scrollbar_thumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.left, 200.0);
  for (double left : {0.0, 37.0, 120.0, 200.0}) {
    view.set_first_frame(first_frame_for_thumb(view, 400.0, 16.0, left));
    EXPECT_NEAR(scrollbar_thumb(view, 400.0, 16.0).left, left, 1e-9);
  }
  EXPECT_DOUBLE_EQ(first_frame_for_thumb(view, 400.0, 16.0, -50.0), 0.0);
  EXPECT_DOUBLE_EQ(first_frame_for_thumb(view, 400.0, 16.0, 999.0), 200.0);
}

TEST(TimelineScrollbar, ThumbKeepsItsMinimumWidth) {
  const TimelineView view = view_of(400.0, 100000, 1.0);
  const ScrollbarThumb thumb = scrollbar_thumb(view, 400.0, 16.0);
  EXPECT_DOUBLE_EQ(thumb.width, 16.0);
}

}  // namespace
}  // namespace c2g2::viewer
