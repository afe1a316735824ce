// Drawing of the timeline widget into an ImGui draw list (no input
// handling): what one frame shows once its input has been applied. Internal
// to the widget.
#pragma once

#include <cstdint>

#include <imgui.h>

#include "timeline/timeline_scrollbar.h"
#include "timeline/timeline_widget.h"

namespace c2g2::viewer {

struct TimelineScene {
  const TimelineInput& input;
  const TimelineState& state;  // view, layout, selected pin
  const TimelineStyle& style;
  FrameInterval selection;  // including a drag under way
  double playhead_seconds = 0.0;
  int current_take = -1;
  int64_t moving_pin_from = -1;  // a pin being dragged is drawn at moving_pin_to
  int64_t moving_pin_to = -1;
  ScrollbarThumb thumb;
  bool thumb_active = false;
};

void paint_timeline(ImDrawList* draw, const TimelineScene& scene);

}  // namespace c2g2::viewer
