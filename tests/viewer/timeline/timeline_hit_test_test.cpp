#include "timeline/timeline_hit_test.h"

#include <gtest/gtest.h>

namespace c2g2::viewer {
namespace {

TimelineView tenPixelsPerFrame(int64_t frames) {
  TimelineView view;
  view.setViewport(1000.0, frames);
  view.setZoomAbout(0.0, 10.0);
  return view;
}

TEST(TimelineHitTest, DragTouchesWholeFramesInEitherDirection) {
  EXPECT_EQ(intervalTouchedByDrag(2.5, 7.2, 100), (FrameInterval{2, 8}));
  EXPECT_EQ(intervalTouchedByDrag(7.2, 2.5, 100), (FrameInterval{2, 8}));
  EXPECT_EQ(intervalTouchedByDrag(4.1, 4.9, 100), (FrameInterval{4, 5}));
  EXPECT_EQ(intervalTouchedByDrag(-3.0, 250.0, 100), (FrameInterval{0, 100}));
  EXPECT_TRUE(intervalTouchedByDrag(1.0, 2.0, 0).empty());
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
  const TimelineView view = tenPixelsPerFrame(100);
  const FrameInterval selection{10, 20};  // pixels 100 .. 200
  EXPECT_EQ(hitSelectionEdge(selection, view, 100.0, 4.0), SelectionEdge::Begin);
  EXPECT_EQ(hitSelectionEdge(selection, view, 96.5, 4.0), SelectionEdge::Begin);
  EXPECT_EQ(hitSelectionEdge(selection, view, 203.0, 4.0), SelectionEdge::End);
  EXPECT_EQ(hitSelectionEdge(selection, view, 150.0, 4.0), SelectionEdge::None);
  EXPECT_EQ(hitSelectionEdge(selection, view, 95.0, 4.0), SelectionEdge::None);
  EXPECT_EQ(hitSelectionEdge(FrameInterval{}, view, 0.0, 4.0), SelectionEdge::None);
  // Both edges in reach: the nearer wins.
  const FrameInterval narrow{10, 11};  // pixels 100 .. 110
  EXPECT_EQ(hitSelectionEdge(narrow, view, 103.0, 8.0), SelectionEdge::Begin);
  EXPECT_EQ(hitSelectionEdge(narrow, view, 107.0, 8.0), SelectionEdge::End);
}

TEST(TimelineHitTest, PinsAreHitWithinTheirRadius) {
  const TimelineView view = tenPixelsPerFrame(100);
  const std::vector<int64_t> pins = {5, 8};  // pixels 50 and 80
  EXPECT_EQ(hitPin(pins, view, 52.0, 5.0), 0);
  EXPECT_EQ(hitPin(pins, view, 76.0, 5.0), 1);
  EXPECT_EQ(hitPin(pins, view, 65.0, 5.0), -1);
  EXPECT_EQ(hitPin(pins, view, 63.0, 20.0), 0);  // both in reach: the nearer
  EXPECT_EQ(hitPin(pins, view, 67.0, 20.0), 1);
  EXPECT_EQ(hitPin({}, view, 50.0, 5.0), -1);
}

}  // namespace
}  // namespace c2g2::viewer
