#include "timeline/timeline_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace c2g2::viewer {

namespace {

void require_finite(double value, const char* what) {
  if (!std::isfinite(value)) throw std::runtime_error(std::string("timeline view: ") + what + " is not finite");
}

}  // namespace

void TimelineView::set_viewport(double width_pixels, int64_t frame_count) {
  require_finite(width_pixels, "lane width");
  if (width_pixels < 0.0) throw std::runtime_error("timeline view: lane width is negative");
  if (frame_count < 0) throw std::runtime_error("timeline view: frame count is negative");
  width_pixels_ = width_pixels;
  frame_count_ = frame_count;
  set_first_frame(first_frame_);
}

double TimelineView::max_first_frame() const {
  return std::max(0.0, static_cast<double>(frame_count_) - visible_frames());
}

int64_t TimelineView::frame_at_pixel(double pixel) const {
  if (frame_count_ == 0) return 0;
  const double frame = std::floor(pixel_to_frame(pixel));
  return static_cast<int64_t>(std::clamp(frame, 0.0, static_cast<double>(frame_count_ - 1)));
}

int64_t TimelineView::boundary_at_pixel(double pixel) const {
  const double boundary = std::round(pixel_to_frame(pixel));
  return static_cast<int64_t>(std::clamp(boundary, 0.0, static_cast<double>(frame_count_)));
}

void TimelineView::set_zoom_about(double pixel, double pixels_per_frame) {
  require_finite(pixel, "zoom anchor");
  require_finite(pixels_per_frame, "zoom");
  if (pixels_per_frame <= 0.0) throw std::runtime_error("timeline view: zoom must be positive");
  const double anchor_frame = pixel_to_frame(pixel);
  pixels_per_frame_ = std::clamp(pixels_per_frame, kMinPixelsPerFrame, kMaxPixelsPerFrame);
  set_first_frame(anchor_frame - pixel / pixels_per_frame_);
}

void TimelineView::set_first_frame(double frame) {
  require_finite(frame, "scroll position");
  first_frame_ = std::clamp(frame, 0.0, max_first_frame());
}

void TimelineView::fit_all() {
  if (frame_count_ > 0 && width_pixels_ > 0.0) {
    pixels_per_frame_ =
        std::clamp(width_pixels_ / static_cast<double>(frame_count_), kMinPixelsPerFrame, kMaxPixelsPerFrame);
  }
  first_frame_ = 0.0;
}

void TimelineView::ensure_visible(int64_t frame) {
  const double cell_begin = static_cast<double>(frame);
  const double cell_end = cell_begin + 1.0;
  if (cell_begin < first_frame_ || visible_frames() < 1.0) {
    set_first_frame(cell_begin);
  } else if (cell_end > first_frame_ + visible_frames()) {
    set_first_frame(cell_end - visible_frames());
  }
}

}  // namespace c2g2::viewer
