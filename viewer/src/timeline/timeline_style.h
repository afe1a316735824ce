// Colours and sizes of the timeline widget (ImGui colours, pixels).
#pragma once

#include <imgui.h>

namespace c2g2::viewer {

struct TimelineStyle {
  // Sizes.
  float header_width = 132.0f;  // lane names on the left
  float ruler_height = 30.0f;
  float pin_lane_height = 16.0f;
  float audio_lane_height = 56.0f;
  float take_lane_height = 24.0f;
  float scrollbar_height = 12.0f;
  float pin_radius = 5.0f;              // half the diamond's width; also its hit radius
  float edge_grab_pixels = 4.0f;        // how near a selection edge a press grabs it
  float wheel_zoom_factor = 1.25f;      // zoom per wheel notch
  float wheel_scroll_fraction = 0.15f;  // of the lane width per shift+wheel notch

  // Colours.
  ImU32 background = IM_COL32(24, 26, 30, 255);
  ImU32 header_background = IM_COL32(34, 37, 43, 255);
  ImU32 ruler_background = IM_COL32(40, 43, 50, 255);
  ImU32 lane_background = IM_COL32(30, 33, 38, 255);
  ImU32 lane_separator = IM_COL32(14, 15, 18, 255);
  ImU32 current_take_background = IM_COL32(46, 58, 80, 255);
  ImU32 current_take_marker = IM_COL32(90, 160, 255, 255);
  ImU32 compare_take_marker = IM_COL32(255, 170, 60, 255);
  ImU32 edited_interval = IM_COL32(120, 200, 140, 150);
  ImU32 tick_major = IM_COL32(180, 184, 192, 255);
  ImU32 tick_minor = IM_COL32(110, 114, 122, 255);
  ImU32 text = IM_COL32(220, 222, 228, 255);
  ImU32 text_dim = IM_COL32(140, 144, 152, 255);
  ImU32 waveform = IM_COL32(110, 170, 210, 255);
  ImU32 waveform_axis = IM_COL32(70, 80, 92, 255);
  ImU32 onset = IM_COL32(255, 200, 80, 200);
  ImU32 selection_fill = IM_COL32(255, 255, 255, 36);
  ImU32 selection_edge = IM_COL32(255, 255, 255, 170);
  ImU32 pin = IM_COL32(230, 120, 200, 255);
  ImU32 pin_selected = IM_COL32(255, 240, 120, 255);
  ImU32 pin_line = IM_COL32(230, 120, 200, 70);
  ImU32 playhead = IM_COL32(255, 80, 70, 255);
  ImU32 live_ready = IM_COL32(90, 190, 120, 170);     // frames the stream has computed
  ImU32 live_latency = IM_COL32(255, 170, 60, 110);   // from poses ready to speech received
  ImU32 live_received = IM_COL32(255, 170, 60, 255);  // the edge of the speech received
  ImU32 live_stroke = IM_COL32(80, 230, 255, 255);
  ImU32 live_onset = IM_COL32(255, 200, 60, 255);
};

}  // namespace c2g2::viewer
