// Geometry of the timeline's horizontal scrollbar: the thumb shows the
// visible frames within the whole timeline. Pure arithmetic (track pixels).
#pragma once

#include "timeline/timeline_view.h"

namespace c2g2::viewer {

struct ScrollbarThumb {
  double left = 0.0;  // from the track's left edge
  double width = 0.0;
};

// The thumb for `view` on a track `track_width` pixels wide, at least
// `min_thumb_width` wide (and at most the track).
ScrollbarThumb scrollbar_thumb(const TimelineView& view, double track_width, double min_thumb_width);

// The first frame that puts the thumb's left edge at `thumb_left` (clamped).
double first_frame_for_thumb(const TimelineView& view, double track_width, double min_thumb_width, double thumb_left);

}  // namespace c2g2::viewer
