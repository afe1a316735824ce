// TimelineView: the mapping between frames and the pixels of the timeline's
// lanes (zoom in pixels per frame, scroll as the frame at the left edge).
// Pure arithmetic, no ImGui, so it is tested on its own.
//
// Convention: frame f is the instant f / fps and is drawn at frame_to_pixel(f);
// its cell is [f, f + 1), so the frame shown while the playhead is at pixel x
// is the cell under x (frame_at_pixel) and interval edges sit on cell
// boundaries (boundary_at_pixel). Pixels are relative to the lanes' left edge.
#pragma once

#include <cstdint>

namespace c2g2::viewer {

class TimelineView {
 public:
  static constexpr double kMinPixelsPerFrame = 1e-3;  // a 1000-px lane holds 18 hours at 15 fps
  static constexpr double kMaxPixelsPerFrame = 64.0;

  // Lane width in pixels and the number of frames in the timeline; the
  // scroll is clamped to the new range. Negative or non-finite values throw.
  void set_viewport(double width_pixels, int64_t frame_count);

  double width_pixels() const { return width_pixels_; }
  int64_t frame_count() const { return frame_count_; }
  double pixels_per_frame() const { return pixels_per_frame_; }
  double first_frame() const { return first_frame_; }
  double visible_frames() const { return width_pixels_ / pixels_per_frame_; }
  // The largest first frame that still fills the lane (0 when all fits).
  double max_first_frame() const;

  double frame_to_pixel(double frame) const { return (frame - first_frame_) * pixels_per_frame_; }
  double pixel_to_frame(double pixel) const { return first_frame_ + pixel / pixels_per_frame_; }
  // The frame whose cell holds `pixel`, within [0, frame_count - 1] (0 when
  // there are no frames).
  int64_t frame_at_pixel(double pixel) const;
  // The cell boundary nearest `pixel`, within [0, frame_count].
  int64_t boundary_at_pixel(double pixel) const;

  // Zoom (clamped to [kMinPixelsPerFrame, kMaxPixelsPerFrame]) keeping the
  // frame under `pixel` where it is, as far as the scroll limits allow.
  void set_zoom_about(double pixel, double pixels_per_frame);
  void zoom_about(double pixel, double factor) { set_zoom_about(pixel, pixels_per_frame_ * factor); }
  void set_first_frame(double frame);
  void scroll_by_pixels(double pixels) { set_first_frame(first_frame_ + pixels / pixels_per_frame_); }
  // The whole timeline in the lane, from frame 0.
  void fit_all();
  // Scrolls the least needed so that `frame`'s cell is inside the lane.
  void ensure_visible(int64_t frame);

 private:
  double width_pixels_ = 0.0;
  int64_t frame_count_ = 0;
  double pixels_per_frame_ = 8.0;
  double first_frame_ = 0.0;
};

}  // namespace c2g2::viewer
