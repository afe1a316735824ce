#include "timeline/timeline_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace c2g2::viewer {
namespace {

TimelineView makeView(double width, int64_t frames, double pixelsPerFrame, double firstFrame) {
  TimelineView view;
  view.setViewport(width, frames);
  view.setZoomAbout(0.0, pixelsPerFrame);
  view.setFirstFrame(firstFrame);
  return view;
}

TEST(TimelineView, FramesAndPixelsRoundTrip) {
  const TimelineView view = makeView(800.0, 1000, 4.0, 100.0);
  EXPECT_DOUBLE_EQ(view.frameToPixel(100.0), 0.0);
  EXPECT_DOUBLE_EQ(view.frameToPixel(150.0), 200.0);
  EXPECT_DOUBLE_EQ(view.pixelToFrame(200.0), 150.0);
  EXPECT_DOUBLE_EQ(view.visibleFrames(), 200.0);
  for (double pixel : {-30.0, 0.0, 1.5, 333.3, 799.0}) {
    EXPECT_NEAR(view.frameToPixel(view.pixelToFrame(pixel)), pixel, 1e-9);
  }
}

TEST(TimelineView, ZoomIsClamped) {
  TimelineView view = makeView(800.0, 1000, 4.0, 0.0);
  view.setZoomAbout(0.0, 1e9);
  EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), TimelineView::kMaxPixelsPerFrame);
  view.setZoomAbout(0.0, 1e-9);
  EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), TimelineView::kMinPixelsPerFrame);
}

TEST(TimelineView, ZoomAboutAPixelKeepsTheFrameUnderIt) {
  for (double pixel : {0.0, 123.0, 400.5, 799.0}) {
    for (double factor : {1.25, 0.8, 3.0, 0.5}) {
      TimelineView view = makeView(800.0, 100000, 2.0, 40000.0);
      const double before = view.pixelToFrame(pixel);
      view.zoomAbout(pixel, factor);
      EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), 2.0 * factor);
      EXPECT_NEAR(view.pixelToFrame(pixel), before, 1e-9) << "pixel " << pixel << " factor " << factor;
    }
  }
}

TEST(TimelineView, ZoomOutAtTheStartStaysInsideTheTimeline) {
  TimelineView view = makeView(800.0, 1000, 8.0, 0.0);
  view.zoomAbout(400.0, 0.5);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 0.0);
  EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), 4.0);
}

TEST(TimelineView, ScrollIsClampedToTheTimeline) {
  TimelineView view = makeView(800.0, 1000, 4.0, 0.0);
  view.setFirstFrame(-5.0);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 0.0);
  view.setFirstFrame(1e9);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 1000.0 - 200.0);
  EXPECT_DOUBLE_EQ(view.maxFirstFrame(), 800.0);
  view.scrollByPixels(-400.0);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 700.0);
  // Everything visible: no scrolling at all.
  view.setZoomAbout(0.0, 0.5);
  EXPECT_DOUBLE_EQ(view.maxFirstFrame(), 0.0);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 0.0);
}

TEST(TimelineView, ShrinkingTheTimelineClampsTheScroll) {
  TimelineView view = makeView(800.0, 1000, 4.0, 800.0);
  view.setViewport(800.0, 300);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 100.0);
}

TEST(TimelineView, FitAllShowsEveryFrame) {
  TimelineView view = makeView(900.0, 300, 50.0, 100.0);
  view.fitAll();
  EXPECT_DOUBLE_EQ(view.firstFrame(), 0.0);
  EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), 3.0);
  EXPECT_DOUBLE_EQ(view.frameToPixel(300.0), 900.0);
  // Few frames: the zoom limit wins.
  view.setViewport(900.0, 2);
  view.fitAll();
  EXPECT_DOUBLE_EQ(view.pixelsPerFrame(), TimelineView::kMaxPixelsPerFrame);
}

TEST(TimelineView, FrameAtPixelIsTheCellUnderIt) {
  const TimelineView view = makeView(800.0, 50, 10.0, 0.0);
  EXPECT_EQ(view.frameAtPixel(0.0), 0);
  EXPECT_EQ(view.frameAtPixel(9.99), 0);
  EXPECT_EQ(view.frameAtPixel(10.0), 1);
  EXPECT_EQ(view.frameAtPixel(255.0), 25);
  EXPECT_EQ(view.frameAtPixel(-40.0), 0);
  EXPECT_EQ(view.frameAtPixel(5000.0), 49);
  TimelineView empty;
  empty.setViewport(800.0, 0);
  EXPECT_EQ(empty.frameAtPixel(100.0), 0);
}

TEST(TimelineView, BoundaryAtPixelIsTheNearestCellEdge) {
  const TimelineView view = makeView(800.0, 50, 10.0, 0.0);
  EXPECT_EQ(view.boundaryAtPixel(14.0), 1);
  EXPECT_EQ(view.boundaryAtPixel(16.0), 2);
  EXPECT_EQ(view.boundaryAtPixel(-16.0), 0);
  EXPECT_EQ(view.boundaryAtPixel(5000.0), 50);
}

TEST(TimelineView, EnsureVisibleScrollsTheLeastNeeded) {
  TimelineView view = makeView(100.0, 1000, 10.0, 50.0);  // cells 50 .. 59 visible
  view.ensureVisible(55);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 50.0);
  view.ensureVisible(70);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 61.0);  // cell 70 ends at the right edge
  view.ensureVisible(20);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 20.0);
}

TEST(TimelineView, BadValuesThrow) {
  TimelineView view;
  EXPECT_THROW(view.setViewport(std::nan(""), 10), std::runtime_error);
  EXPECT_THROW(view.setViewport(-1.0, 10), std::runtime_error);
  EXPECT_THROW(view.setViewport(100.0, -1), std::runtime_error);
  view.setViewport(100.0, 10);
  EXPECT_THROW(view.setZoomAbout(0.0, 0.0), std::runtime_error);
  EXPECT_THROW(view.setZoomAbout(0.0, std::nan("")), std::runtime_error);
  EXPECT_THROW(view.setFirstFrame(INFINITY), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer
