#include "timeline/timeline_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace c2g2::viewer {
namespace {

TimelineView make_view(double width, int64_t frames, double pixels_per_frame, double first_frame) {
  TimelineView view;
  view.set_viewport(width, frames);
  view.set_zoom_about(0.0, pixels_per_frame);
  view.set_first_frame(first_frame);
  return view;
}

TEST(TimelineView, FramesAndPixelsRoundTrip) {
  const TimelineView view = make_view(800.0, 1000, 4.0, 100.0);
  EXPECT_DOUBLE_EQ(view.frame_to_pixel(100.0), 0.0);
  EXPECT_DOUBLE_EQ(view.frame_to_pixel(150.0), 200.0);
  EXPECT_DOUBLE_EQ(view.pixel_to_frame(200.0), 150.0);
  EXPECT_DOUBLE_EQ(view.visible_frames(), 200.0);
  for (double pixel : {-30.0, 0.0, 1.5, 333.3, 799.0}) {
    EXPECT_NEAR(view.frame_to_pixel(view.pixel_to_frame(pixel)), pixel, 1e-9);
  }
}

TEST(TimelineView, ZoomIsClamped) {
  TimelineView view = make_view(800.0, 1000, 4.0, 0.0);
  view.set_zoom_about(0.0, 1e9);
  EXPECT_DOUBLE_EQ(view.pixels_per_frame(), TimelineView::kMaxPixelsPerFrame);
  view.set_zoom_about(0.0, 1e-9);
  EXPECT_DOUBLE_EQ(view.pixels_per_frame(), TimelineView::kMinPixelsPerFrame);
}

TEST(TimelineView, ZoomAboutAPixelKeepsTheFrameUnderIt) {
  for (double pixel : {0.0, 123.0, 400.5, 799.0}) {
    for (double factor : {1.25, 0.8, 3.0, 0.5}) {
      TimelineView view = make_view(800.0, 100000, 2.0, 40000.0);
      const double before = view.pixel_to_frame(pixel);
      view.zoom_about(pixel, factor);
      EXPECT_DOUBLE_EQ(view.pixels_per_frame(), 2.0 * factor);
      EXPECT_NEAR(view.pixel_to_frame(pixel), before, 1e-9) << "pixel " << pixel << " factor " << factor;
    }
  }
}

TEST(TimelineView, ZoomOutAtTheStartStaysInsideTheTimeline) {
  TimelineView view = make_view(800.0, 1000, 8.0, 0.0);
  view.zoom_about(400.0, 0.5);
  EXPECT_DOUBLE_EQ(view.first_frame(), 0.0);
  EXPECT_DOUBLE_EQ(view.pixels_per_frame(), 4.0);
}

TEST(TimelineView, ScrollIsClampedToTheTimeline) {
  TimelineView view = make_view(800.0, 1000, 4.0, 0.0);
  view.set_first_frame(-5.0);
  EXPECT_DOUBLE_EQ(view.first_frame(), 0.0);
  view.set_first_frame(1e9);
  EXPECT_DOUBLE_EQ(view.first_frame(), 1000.0 - 200.0);
  EXPECT_DOUBLE_EQ(view.max_first_frame(), 800.0);
  view.scroll_by_pixels(-400.0);
  EXPECT_DOUBLE_EQ(view.first_frame(), 700.0);
  // Everything visible: no scrolling at all.
  view.set_zoom_about(0.0, 0.5);
  EXPECT_DOUBLE_EQ(view.max_first_frame(), 0.0);
  EXPECT_DOUBLE_EQ(view.first_frame(), 0.0);
}

TEST(TimelineView, ShrinkingTheTimelineClampsTheScroll) {
  TimelineView view = make_view(800.0, 1000, 4.0, 800.0);
  view.set_viewport(800.0, 300);
  EXPECT_DOUBLE_EQ(view.first_frame(), 100.0);
}

TEST(TimelineView, FitAllShowsEveryFrame) {
  TimelineView view = make_view(900.0, 300, 50.0, 100.0);
  view.fit_all();
  EXPECT_DOUBLE_EQ(view.first_frame(), 0.0);
  EXPECT_DOUBLE_EQ(view.pixels_per_frame(), 3.0);
  EXPECT_DOUBLE_EQ(view.frame_to_pixel(300.0), 900.0);
  // Few frames: the zoom limit wins.
  view.set_viewport(900.0, 2);
  view.fit_all();
  EXPECT_DOUBLE_EQ(view.pixels_per_frame(), TimelineView::kMaxPixelsPerFrame);
}

TEST(TimelineView, FrameAtPixelIsTheCellUnderIt) {
  const TimelineView view = make_view(800.0, 50, 10.0, 0.0);
  EXPECT_EQ(view.frame_at_pixel(0.0), 0);
  EXPECT_EQ(view.frame_at_pixel(9.99), 0);
  EXPECT_EQ(view.frame_at_pixel(10.0), 1);
  EXPECT_EQ(view.frame_at_pixel(255.0), 25);
  EXPECT_EQ(view.frame_at_pixel(-40.0), 0);
  EXPECT_EQ(view.frame_at_pixel(5000.0), 49);
  TimelineView empty;
  empty.set_viewport(800.0, 0);
  EXPECT_EQ(empty.frame_at_pixel(100.0), 0);
}

TEST(TimelineView, BoundaryAtPixelIsTheNearestCellEdge) {
  const TimelineView view = make_view(800.0, 50, 10.0, 0.0);
  EXPECT_EQ(view.boundary_at_pixel(14.0), 1);
  EXPECT_EQ(view.boundary_at_pixel(16.0), 2);
  EXPECT_EQ(view.boundary_at_pixel(-16.0), 0);
  EXPECT_EQ(view.boundary_at_pixel(5000.0), 50);
}

TEST(TimelineView, EnsureVisibleScrollsTheLeastNeeded) {
  TimelineView view = make_view(100.0, 1000, 10.0, 50.0);  // cells 50 .. 59 visible
  view.ensure_visible(55);
  EXPECT_DOUBLE_EQ(view.first_frame(), 50.0);
  view.ensure_visible(70);
  EXPECT_DOUBLE_EQ(view.first_frame(), 61.0);  // cell 70 ends at the right edge
  view.ensure_visible(20);
  EXPECT_DOUBLE_EQ(view.first_frame(), 20.0);
}

TEST(TimelineView, BadValuesThrow) {
  TimelineView view;
  EXPECT_THROW(view.set_viewport(std::nan(""), 10), std::runtime_error);
  EXPECT_THROW(view.set_viewport(-1.0, 10), std::runtime_error);
  EXPECT_THROW(view.set_viewport(100.0, -1), std::runtime_error);
  view.set_viewport(100.0, 10);
  EXPECT_THROW(view.set_zoom_about(0.0, 0.0), std::runtime_error);
  EXPECT_THROW(view.set_zoom_about(0.0, std::nan("")), std::runtime_error);
  EXPECT_THROW(view.set_first_frame(INFINITY), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer
