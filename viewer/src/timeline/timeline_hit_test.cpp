#include "timeline/timeline_hit_test.h"

#include <algorithm>
#include <cmath>

namespace c2g2::viewer {

FrameInterval interval_touched_by_drag(double anchor, double current, int64_t frame_count) {
  if (frame_count <= 0) return {};
  const double last = static_cast<double>(frame_count - 1);
  const double low = std::clamp(std::floor(std::min(anchor, current)), 0.0, last);
  const double high = std::clamp(std::floor(std::max(anchor, current)), 0.0, last);
  return {static_cast<int64_t>(low), static_cast<int64_t>(high) + 1};
}

SelectionEdge hit_selection_edge(const FrameInterval& selection, const TimelineView& view, double pixel,
                                 double grab_pixels) {
  if (selection.empty()) return SelectionEdge::kNone;
  const double to_begin = std::fabs(pixel - view.frame_to_pixel(static_cast<double>(selection.begin)));
  const double to_end = std::fabs(pixel - view.frame_to_pixel(static_cast<double>(selection.end)));
  if (to_begin > grab_pixels && to_end > grab_pixels) return SelectionEdge::kNone;
  return to_begin < to_end ? SelectionEdge::kBegin : SelectionEdge::kEnd;
}

int hit_pin(const std::vector<int64_t>& pin_frames, const TimelineView& view, double pixel, double radius_pixels) {
  int nearest = -1;
  double nearest_distance = radius_pixels;
  for (size_t i = 0; i < pin_frames.size(); ++i) {
    const double distance = std::fabs(pixel - view.frame_to_pixel(static_cast<double>(pin_frames[i])));
    if (distance <= nearest_distance) {
      nearest = static_cast<int>(i);
      nearest_distance = distance;
    }
  }
  return nearest;
}

}  // namespace c2g2::viewer
