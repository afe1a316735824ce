// The timeline widget (Dear ImGui 1.86, draw-list code, shaped like
// ImSequencer / im-neo-sequencer): frame ruler, keyframe pins, the audio
// waveform with onsets, one lane per take, live mode's lane, the selection
// band and the playhead, with zoom and scroll.
//
// It owns no document data. Each frame the app passes a TimelineInput
// describing the document, the widget's own TimelineState by pointer (zoom,
// scroll, drags, the selected pin), and applies the TimelineEvents it gets
// back; nothing is changed behind its back.
//
// Mouse: left press/drag on the ruler, the pin lane's empty space or the
// audio lane scrubs the playhead; a drag in a take lane selects the frames
// it touches, [begin, end), and a press near a selection edge drags that
// edge; a press on a take lane makes it the current take; right-click on a
// lane requests a pin at the frame under the cursor; a press on a pin
// selects it and a drag moves it. Wheel zooms about the cursor, shift+wheel
// (or a horizontal wheel) and the scrollbar below the lanes scroll. Keys while the timeline
// has focus: Delete removes the selected pin, Home / End move the playhead
// to the first / last frame, Escape clears the selection.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <imgui.h>

#include "timeline/timeline_hit_test.h"
#include "timeline/timeline_style.h"
#include "timeline/timeline_view.h"
#include "timeline/waveform_summary.h"

namespace c2g2::viewer {

struct TimelineTake {
  std::string name;
  std::vector<FrameInterval> edited_intervals;  // intervals that were in-betweened
};

// Live mode's lane, below the take lanes: the frames the stream has
// computed, the band between them and the speech received so far (the
// latency as it runs), the gesture strokes the stream reported and the speech
// onsets it heard (ticks on the audio lane, where the speech is drawn).
struct TimelineLive {
  bool shown = false;
  int64_t frames_ready = 0;  // [0, frame_count]
  double received_seconds = 0.0;
  std::vector<double> stroke_seconds;
  std::vector<double> onset_seconds;
  double p95_latency_seconds = 0.0;  // NaN before the first frame is ready
};

struct TimelineInput {
  int64_t frame_count = 0;
  double fps = 15.0;
  const WaveformSummary* waveform = nullptr;  // not owned; null or empty: no audio
  std::vector<int64_t> onset_frames;          // ascending
  std::vector<TimelineTake> takes;
  int current_take = -1;            // -1: none
  int compare_take = -1;            // -1: none
  std::vector<int64_t> pin_frames;  // ascending, no repeats
  FrameInterval selection;          // empty: none
  double playhead_seconds = 0.0;
  TimelineLive live;

  // Take lanes and the live lane.
  int lane_count() const { return static_cast<int>(takes.size()) + (live.shown ? 1 : 0); }
};

enum class TimelineDrag { kNone, kScrub, kSelect, kSelectBegin, kSelectEnd, kPin, kScrollbar };

// Where the widget drew its parts in the last frame (screen pixels).
struct TimelineLayout {
  ImVec2 min{0.0f, 0.0f};
  ImVec2 max{0.0f, 0.0f};
  float lanes_left = 0.0f;  // x of frame position TimelineView pixel 0
  float lanes_right = 0.0f;
  float ruler_top = 0.0f;
  float pin_lane_top = 0.0f;
  float audio_lane_top = 0.0f;
  float take_lanes_top = 0.0f;
  float take_lane_height = 0.0f;
  float scrollbar_top = 0.0f;
  float take_lane_top(int take) const { return take_lanes_top + take_lane_height * static_cast<float>(take); }
};

struct TimelineState {
  TimelineView view;
  bool fit_requested = true;    // fit the whole timeline at the next draw (set it again after loading)
  bool follow_playhead = true;  // scroll to keep a moving playhead in view
  int64_t selected_pin = -1;    // frame of the selected pin, -1: none

  // The drag under way (widget bookkeeping; the app leaves it alone).
  TimelineDrag drag = TimelineDrag::kNone;
  float drag_press_x = 0.0f;       // screen x of the press
  double drag_anchor_frame = 0.0;  // frame position of the press
  bool drag_moved = false;         // past ImGui's drag threshold
  FrameInterval drag_selection;    // the selection the drag makes (kSelect / edge drags)
  int64_t drag_pin_from = -1;
  int64_t drag_pin_to = -1;
  double drag_grab_offset = 0.0;  // pin: frames from the pin to the press; scrollbar: pixels into the thumb
  double last_playhead_seconds = -1.0;

  TimelineLayout layout;
};

struct TimelineEvents {
  bool playhead_moved = false;
  double playhead_seconds = 0.0;  // on a frame start: frame / fps

  bool selection_changed = false;  // every frame the selection changes during a drag
  FrameInterval selection;
  bool selection_finished = false;  // the drag that changed it was released (one undo step)

  bool take_chosen = false;
  int take = -1;

  bool pin_requested = false;
  int64_t pin_request_frame = -1;
  int pin_request_take = -1;  // the take lane clicked, or the current take on other lanes

  bool pin_selected = false;  // state->selected_pin changed (-1: deselected)

  bool pin_moved = false;  // on release; never onto a frame that holds another pin
  int64_t pin_moved_from = -1;
  int64_t pin_moved_to = -1;

  bool pin_removed = false;
  int64_t pin_removed_frame = -1;

  int64_t hovered_frame = -1;  // frame under the mouse in the lanes, -1 when not hovered
};

// Draws the timeline as a child window `id` of `size` (0 width: the available
// width; 0 height: the natural height of its lanes) at the cursor. Throws
// std::runtime_error before drawing anything when `input` is inconsistent
// (fps, counts, take indices, unsorted pins or onsets) or `state` is null.
TimelineEvents draw_timeline(const char* id, const TimelineInput& input, TimelineState* state,
                             const TimelineStyle& style = TimelineStyle(), ImVec2 size = ImVec2(0.0f, 0.0f));

// The natural height of the timeline for `lane_count` take (and live) lanes.
float timeline_height(const TimelineStyle& style, int lane_count);

}  // namespace c2g2::viewer
