#include "timeline/timeline_hit_test.h"

#include <gtest/gtest.h>

namespace c2g2::viewer {
namespace {

TimelineView ten_pixels_per_frame(int64_t frames) {
  TimelineView view;
  view.set_viewport(1000.0, frames);
  view.set_zoom_about(0.0, 10.0);
  return view;
}

TEST(TimelineHitTest, DragTouchesWholeFramesInEitherDirection) {
  EXPECT_EQ(interval_touched_by_drag(2.5, 7.2, 100), (FrameInterval{2, 8}));
  EXPECT_EQ(interval_touched_by_drag(7.2, 2.5, 100), (FrameInterval{2, 8}));
  EXPECT_EQ(interval_touched_by_drag(4.1, 4.9, 100), (FrameInterval{4, 5}));
  EXPECT_EQ(interval_touched_by_drag(-3.0, 250.0, 100), (FrameInterval{0, 100}));
  EXPECT_TRUE(interval_touched_by_drag(1.0, 2.0, 0).empty());
}

TEST(TimelineHitTest, FrameIntervalBasics) {
  const FrameInterval interval{3, 7};
  EXPECT_EQ(interval.length(), 4);
  EXPECT_TRUE(interval.contains(3));
  EXPECT_FALSE(interval.contains(7));
  EXPECT_TRUE((FrameInterval{5, 5}).empty());
  EXPECT_EQ((FrameInterval{6, 2}).length(), 0);
}

TEST(TimelineHitTest, SelectionEdges) {
  const TimelineView view = ten_pixels_per_frame(100);
  const FrameInterval selection{10, 20};  // pixels 100 .. 200
  EXPECT_EQ(hit_selection_edge(selection, view, 100.0, 4.0), SelectionEdge::kBegin);
  EXPECT_EQ(hit_selection_edge(selection, view, 96.5, 4.0), SelectionEdge::kBegin);
  EXPECT_EQ(hit_selection_edge(selection, view, 203.0, 4.0), SelectionEdge::kEnd);
  EXPECT_EQ(hit_selection_edge(selection, view, 150.0, 4.0), SelectionEdge::kNone);
  EXPECT_EQ(hit_selection_edge(selection, view, 95.0, 4.0), SelectionEdge::kNone);
  EXPECT_EQ(hit_selection_edge(FrameInterval{}, view, 0.0, 4.0), SelectionEdge::kNone);
  // Both edges in reach: the nearer wins.
  const FrameInterval narrow{10, 11};  // pixels 100 .. 110
  EXPECT_EQ(hit_selection_edge(narrow, view, 103.0, 8.0), SelectionEdge::kBegin);
  EXPECT_EQ(hit_selection_edge(narrow, view, 107.0, 8.0), SelectionEdge::kEnd);
}

TEST(TimelineHitTest, PinsAreHitWithinTheirRadius) {
  const TimelineView view = ten_pixels_per_frame(100);
  const std::vector<int64_t> pins = {5, 8};  // pixels 50 and 80
  EXPECT_EQ(hit_pin(pins, view, 52.0, 5.0), 0);
  EXPECT_EQ(hit_pin(pins, view, 76.0, 5.0), 1);
  EXPECT_EQ(hit_pin(pins, view, 65.0, 5.0), -1);
  EXPECT_EQ(hit_pin(pins, view, 63.0, 20.0), 0);  // both in reach: the nearer
  EXPECT_EQ(hit_pin(pins, view, 67.0, 20.0), 1);
  EXPECT_EQ(hit_pin({}, view, 50.0, 5.0), -1);
}

}  // namespace
}  // namespace c2g2::viewer
