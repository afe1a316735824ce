// Hit tests on the timeline's lanes, in lane pixels (see TimelineView).
#pragma once

#include <cstdint>
#include <vector>

#include "timeline/timeline_view.h"

namespace c2g2::viewer {

// Frames [begin, end); empty when end <= begin.
struct FrameInterval {
  int64_t begin = 0;
  int64_t end = 0;
  bool empty() const { return end <= begin; }
  int64_t length() const { return empty() ? 0 : end - begin; }
  bool contains(int64_t frame) const { return frame >= begin && frame < end; }
  bool operator==(const FrameInterval& other) const { return begin == other.begin && end == other.end; }
  bool operator!=(const FrameInterval& other) const { return !(*this == other); }
};

// The interval of whole frames whose cells a drag from frame position
// `anchor` to `current` touches (in either direction), within [0, frame_count).
FrameInterval interval_touched_by_drag(double anchor, double current, int64_t frame_count);

enum class SelectionEdge { kNone, kBegin, kEnd };

// The edge of `selection` within `grab_pixels` of `pixel` (the nearer one when
// both are), or kNone; always kNone for an empty selection.
SelectionEdge hit_selection_edge(const FrameInterval& selection, const TimelineView& view, double pixel,
                                 double grab_pixels);

// The index in `pin_frames` of the pin drawn nearest `pixel` when it lies
// within `radius_pixels`, else -1.
int hit_pin(const std::vector<int64_t>& pin_frames, const TimelineView& view, double pixel, double radius_pixels);

}  // namespace c2g2::viewer
