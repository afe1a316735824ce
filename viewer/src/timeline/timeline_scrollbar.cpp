#include "timeline/timeline_scrollbar.h"

#include <algorithm>

namespace c2g2::viewer {

ScrollbarThumb scrollbar_thumb(const TimelineView& view, double track_width, double min_thumb_width) {
  ScrollbarThumb thumb;
  track_width = std::max(track_width, 0.0);
  const double frames = static_cast<double>(view.frame_count());
  const double visible_share = frames > 0.0 ? std::min(1.0, view.visible_frames() / frames) : 1.0;
  thumb.width = std::min(track_width, std::max(min_thumb_width, track_width * visible_share));
  const double max_first = view.max_first_frame();
  thumb.left = max_first > 0.0 ? (track_width - thumb.width) * (view.first_frame() / max_first) : 0.0;
  return thumb;
}

double first_frame_for_thumb(const TimelineView& view, double track_width, double min_thumb_width, double thumb_left) {
  const ScrollbarThumb thumb = scrollbar_thumb(view, track_width, min_thumb_width);
  const double travel = track_width - thumb.width;
  if (travel <= 0.0) return 0.0;
  return std::clamp(thumb_left / travel, 0.0, 1.0) * view.max_first_frame();
}

}  // namespace c2g2::viewer
