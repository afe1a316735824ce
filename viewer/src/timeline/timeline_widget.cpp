#include "timeline/timeline_widget.h"

#include <imgui_internal.h>  // SetItemUsingMouseWheel (1.86: keeps the wheel from scrolling the parent)

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "timeline/timeline_painter.h"
#include "timeline/timeline_scrollbar.h"

namespace c2g2::viewer {

namespace {

constexpr float kMinThumbWidth = 16.0f;

enum class Region { kNone, kRuler, kPins, kAudio, kTake, kScrollbar };

void require_sorted(const std::vector<int64_t>& frames, bool strictly, const char* what) {
  for (size_t i = 1; i < frames.size(); ++i) {
    if (frames[i] < frames[i - 1] || (strictly && frames[i] == frames[i - 1])) {
      throw std::runtime_error(std::string("timeline: ") + what + " are not " +
                               (strictly ? "strictly ascending" : "ascending") + " (at index " + std::to_string(i) +
                               ")");
    }
  }
}

void validate(const TimelineInput& input, const TimelineState* state) {
  if (state == nullptr) throw std::runtime_error("timeline: state is null");
  if (!std::isfinite(input.fps) || input.fps <= 0.0) throw std::runtime_error("timeline: fps must be positive");
  if (input.frame_count < 0) throw std::runtime_error("timeline: frame count is negative");
  if (!std::isfinite(input.playhead_seconds)) throw std::runtime_error("timeline: playhead is not finite");
  const int takes = static_cast<int>(input.takes.size());
  if (input.current_take < -1 || input.current_take >= takes) {
    throw std::runtime_error("timeline: current take " + std::to_string(input.current_take) + " is not one of the " +
                             std::to_string(takes) + " takes");
  }
  if (input.compare_take < -1 || input.compare_take >= takes) {
    throw std::runtime_error("timeline: compare take " + std::to_string(input.compare_take) + " is not one of the " +
                             std::to_string(takes) + " takes");
  }
  if (!input.selection.empty() && (input.selection.begin < 0 || input.selection.end > input.frame_count)) {
    throw std::runtime_error("timeline: selection [" + std::to_string(input.selection.begin) + ", " +
                             std::to_string(input.selection.end) + ") lies outside the " +
                             std::to_string(input.frame_count) + " frames");
  }
  const TimelineLive& live = input.live;
  if (live.shown && (live.frames_ready < 0 || live.frames_ready > input.frame_count))
    throw std::runtime_error("timeline: live frames ready " + std::to_string(live.frames_ready) + " lie outside the " +
                             std::to_string(input.frame_count) + " frames");
  if (live.shown && !std::isfinite(live.received_seconds))
    throw std::runtime_error("timeline: live speech received is not finite");
  require_sorted(input.pin_frames, true, "pin frames");
  require_sorted(input.onset_frames, false, "onset frames");
}

bool holds_pin(const std::vector<int64_t>& pins, int64_t frame) {
  return std::binary_search(pins.begin(), pins.end(), frame);
}

// One frame of the widget: reads the mouse and keys, updates the state and
// collects the events, then draws.
class TimelineFrame {
 public:
  TimelineFrame(const TimelineInput& input, TimelineState* state, const TimelineStyle& style)
      : input_(input), state_(*state), style_(style), io_(ImGui::GetIO()) {}

  TimelineEvents run() {
    lay_out();
    forget_missing_pin();
    submit_items();
    if (has_frames()) {
      if (pressed_ != Region::kNone) press();
      if (state_.drag != TimelineDrag::kNone) drag();
      if (right_clicked_ != Region::kNone) request_pin();
      wheel();
      keys();
      follow_playhead();
      hover();
    } else {
      state_.drag = TimelineDrag::kNone;  // nothing left to drag over
    }
    state_.last_playhead_seconds = playhead_seconds();
    paint();
    return events_;
  }

 private:
  bool has_frames() const { return input_.frame_count > 0 && state_.view.width_pixels() >= 1.0; }
  double lane_pixel(float screen_x) const { return static_cast<double>(screen_x - state_.layout.lanes_left); }
  double mouse_frame() const { return state_.view.pixel_to_frame(lane_pixel(io_.MousePos.x)); }
  int64_t frame_under_mouse() const { return state_.view.frame_at_pixel(lane_pixel(io_.MousePos.x)); }
  double playhead_seconds() const {
    return events_.playhead_moved ? events_.playhead_seconds : input_.playhead_seconds;
  }
  int current_take() const { return events_.take_chosen ? events_.take : input_.current_take; }
  bool selection_dragging() const {
    return state_.drag == TimelineDrag::kSelect || state_.drag == TimelineDrag::kSelectBegin ||
           state_.drag == TimelineDrag::kSelectEnd;
  }
  FrameInterval selection() const {
    if (events_.selection_changed || events_.selection_finished) return events_.selection;
    return selection_dragging() && state_.drag_moved ? state_.drag_selection : input_.selection;
  }

  void lay_out() {
    TimelineLayout& layout = state_.layout;
    layout.min = ImGui::GetWindowPos();
    layout.max = ImVec2(layout.min.x + ImGui::GetWindowWidth(), layout.min.y + ImGui::GetWindowHeight());
    layout.lanes_left = std::min(layout.min.x + style_.header_width, layout.max.x);
    layout.lanes_right = layout.max.x;
    layout.ruler_top = layout.min.y;
    layout.pin_lane_top = layout.ruler_top + style_.ruler_height;
    layout.audio_lane_top = layout.pin_lane_top + style_.pin_lane_height;
    layout.take_lanes_top = layout.audio_lane_top + style_.audio_lane_height;
    layout.take_lane_height = style_.take_lane_height;
    layout.scrollbar_top = std::max(layout.take_lanes_top, layout.max.y - style_.scrollbar_height);
    state_.view.set_viewport(layout.lanes_right - layout.lanes_left, input_.frame_count);
    if (state_.fit_requested && state_.view.width_pixels() >= 1.0) {
      state_.view.fit_all();
      state_.fit_requested = false;
    }
  }

  // The app may have removed the selected pin (undo, a new take).
  void forget_missing_pin() {
    if (state_.selected_pin >= 0 && !holds_pin(input_.pin_frames, state_.selected_pin)) select_pin(-1);
    if (state_.drag == TimelineDrag::kPin && !holds_pin(input_.pin_frames, state_.drag_pin_from)) {
      state_.drag = TimelineDrag::kNone;
    }
  }

  void submit(const char* label, ImVec2 min, ImVec2 max, Region region, int take) {
    if (max.x - min.x < 1.0f || max.y - min.y < 1.0f) return;
    ImGui::SetCursorScreenPos(min);
    ImGui::InvisibleButton(label, ImVec2(max.x - min.x, max.y - min.y));
    ImGui::SetItemUsingMouseWheel();
    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      pressed_ = region;
      pressed_take_ = take;
    }
    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      right_clicked_ = region;
      right_clicked_take_ = take;
    }
  }

  void submit_items() {
    const TimelineLayout& l = state_.layout;
    submit("##ruler", ImVec2(l.lanes_left, l.ruler_top), ImVec2(l.lanes_right, l.pin_lane_top), Region::kRuler, -1);
    submit("##pins", ImVec2(l.lanes_left, l.pin_lane_top), ImVec2(l.lanes_right, l.audio_lane_top), Region::kPins, -1);
    submit("##audio", ImVec2(l.lanes_left, l.audio_lane_top), ImVec2(l.lanes_right, l.take_lanes_top),
           Region::kAudio, -1);
    for (int take = 0; take < static_cast<int>(input_.takes.size()); ++take) {
      const float top = l.take_lane_top(take);
      const float bottom = std::min(top + l.take_lane_height, l.scrollbar_top);
      ImGui::PushID(take);
      submit("##take", ImVec2(l.min.x, top), ImVec2(l.lanes_right, bottom), Region::kTake, take);
      ImGui::PopID();
    }
    submit("##scrollbar", ImVec2(l.lanes_left, l.scrollbar_top), l.max, Region::kScrollbar, -1);
  }

  void select_pin(int64_t frame) {
    if (state_.selected_pin == frame) return;
    state_.selected_pin = frame;
    events_.pin_selected = true;
  }

  void start_drag(TimelineDrag kind) {
    state_.drag = kind;
    state_.drag_press_x = io_.MousePos.x;
    state_.drag_anchor_frame = mouse_frame();
    state_.drag_moved = false;
    state_.drag_selection = input_.selection;
  }

  void press() {
    switch (pressed_) {
      case Region::kRuler:
      case Region::kAudio:
        start_drag(TimelineDrag::kScrub);
        break;
      case Region::kPins: {
        const int pin = hit_pin(input_.pin_frames, state_.view, lane_pixel(io_.MousePos.x), style_.pin_radius);
        if (pin < 0) {
          select_pin(-1);
          start_drag(TimelineDrag::kScrub);
          break;
        }
        const int64_t frame = input_.pin_frames[pin];
        select_pin(frame);
        start_drag(TimelineDrag::kPin);
        state_.drag_pin_from = frame;
        state_.drag_pin_to = frame;
        state_.drag_grab_offset = mouse_frame() - static_cast<double>(frame);
        break;
      }
      case Region::kTake: {
        if (io_.MousePos.x >= state_.layout.lanes_left) {
          const SelectionEdge edge =
              hit_selection_edge(input_.selection, state_.view, lane_pixel(io_.MousePos.x), style_.edge_grab_pixels);
          if (edge != SelectionEdge::kNone) {
            start_drag(edge == SelectionEdge::kBegin ? TimelineDrag::kSelectBegin : TimelineDrag::kSelectEnd);
            break;
          }
          start_drag(TimelineDrag::kSelect);
        }
        if (pressed_take_ != input_.current_take) {
          events_.take_chosen = true;
          events_.take = pressed_take_;
        }
        break;
      }
      case Region::kScrollbar: {
        const TimelineLayout& l = state_.layout;
        const double track_width = l.lanes_right - l.lanes_left;
        const ScrollbarThumb thumb = scrollbar_thumb(state_.view, track_width, kMinThumbWidth);
        const double pixel = lane_pixel(io_.MousePos.x);
        start_drag(TimelineDrag::kScrollbar);
        // A press off the thumb centres the thumb there, then drags it.
        const bool on_thumb = pixel >= thumb.left && pixel <= thumb.left + thumb.width;
        state_.drag_grab_offset = on_thumb ? pixel - thumb.left : 0.5 * thumb.width;
        break;
      }
      case Region::kNone:
        break;
    }
  }

  void change_selection(const FrameInterval& selection) {
    state_.drag_moved = true;
    if (selection == state_.drag_selection) return;
    state_.drag_selection = selection;
    events_.selection_changed = true;
    events_.selection = selection;
  }

  bool past_drag_threshold() const { return std::fabs(io_.MousePos.x - state_.drag_press_x) >= io_.MouseDragThreshold; }

  void drag() {
    switch (state_.drag) {
      case TimelineDrag::kScrub: {
        const double seconds = static_cast<double>(frame_under_mouse()) / input_.fps;
        if (seconds != playhead_seconds()) {
          events_.playhead_moved = true;
          events_.playhead_seconds = seconds;
        }
        break;
      }
      case TimelineDrag::kSelect:
        if (state_.drag_moved || past_drag_threshold()) {
          change_selection(interval_touched_by_drag(state_.drag_anchor_frame, mouse_frame(), input_.frame_count));
        }
        break;
      case TimelineDrag::kSelectBegin: {
        const int64_t boundary = state_.view.boundary_at_pixel(lane_pixel(io_.MousePos.x));
        change_selection({std::min(boundary, state_.drag_selection.end - 1), state_.drag_selection.end});
        break;
      }
      case TimelineDrag::kSelectEnd: {
        const int64_t boundary = state_.view.boundary_at_pixel(lane_pixel(io_.MousePos.x));
        change_selection({state_.drag_selection.begin, std::max(boundary, state_.drag_selection.begin + 1)});
        break;
      }
      case TimelineDrag::kPin:
        if (state_.drag_moved || past_drag_threshold()) {
          state_.drag_moved = true;
          const double frame = std::round(mouse_frame() - state_.drag_grab_offset);
          state_.drag_pin_to =
              static_cast<int64_t>(std::clamp(frame, 0.0, static_cast<double>(input_.frame_count - 1)));
        }
        break;
      case TimelineDrag::kScrollbar: {
        const double track_width = state_.layout.lanes_right - state_.layout.lanes_left;
        const double thumb_left = lane_pixel(io_.MousePos.x) - state_.drag_grab_offset;
        state_.view.set_first_frame(first_frame_for_thumb(state_.view, track_width, kMinThumbWidth, thumb_left));
        break;
      }
      case TimelineDrag::kNone:
        break;
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) finish_drag();
  }

  void finish_drag() {
    if (selection_dragging() && state_.drag_moved) {
      events_.selection_finished = true;
      events_.selection = state_.drag_selection;
    }
    if (state_.drag == TimelineDrag::kPin && state_.drag_pin_to != state_.drag_pin_from &&
        !holds_pin(input_.pin_frames, state_.drag_pin_to)) {
      events_.pin_moved = true;
      events_.pin_moved_from = state_.drag_pin_from;
      events_.pin_moved_to = state_.drag_pin_to;
      state_.selected_pin = state_.drag_pin_to;
    }
    state_.drag = TimelineDrag::kNone;
    state_.drag_moved = false;
  }

  void request_pin() {
    if (io_.MousePos.x < state_.layout.lanes_left || right_clicked_ == Region::kScrollbar) return;
    events_.pin_requested = true;
    events_.pin_request_frame = frame_under_mouse();
    events_.pin_request_take = right_clicked_ == Region::kTake ? right_clicked_take_ : current_take();
  }

  bool mouse_over_lanes() const {
    const TimelineLayout& l = state_.layout;
    const ImVec2 mouse = io_.MousePos;
    return ImGui::IsWindowHovered() && mouse.x >= l.lanes_left && mouse.x < l.lanes_right && mouse.y >= l.ruler_top &&
           mouse.y < l.max.y;
  }

  void wheel() {
    if (!mouse_over_lanes()) return;
    const double scroll_step = style_.wheel_scroll_fraction * state_.view.width_pixels();
    if (io_.MouseWheel != 0.0f) {
      if (io_.KeyShift) {
        state_.view.scroll_by_pixels(-io_.MouseWheel * scroll_step);
      } else {
        const double factor =
            std::pow(static_cast<double>(style_.wheel_zoom_factor), static_cast<double>(io_.MouseWheel));
        state_.view.zoom_about(lane_pixel(io_.MousePos.x), factor);
      }
    }
    if (io_.MouseWheelH != 0.0f) state_.view.scroll_by_pixels(-io_.MouseWheelH * scroll_step);
  }

  bool key_pressed(ImGuiKey key) const {
    const int index = ImGui::GetKeyIndex(key);
    return index >= 0 && ImGui::IsKeyPressed(index, false);
  }

  void move_playhead_to(int64_t frame) {
    const double seconds = static_cast<double>(frame) / input_.fps;
    state_.view.ensure_visible(frame);
    if (seconds == playhead_seconds()) return;
    events_.playhead_moved = true;
    events_.playhead_seconds = seconds;
  }

  void keys() {
    if (!ImGui::IsWindowFocused() || io_.WantTextInput) return;
    if (key_pressed(ImGuiKey_Delete) && state_.selected_pin >= 0) {
      events_.pin_removed = true;
      events_.pin_removed_frame = state_.selected_pin;
      if (state_.drag == TimelineDrag::kPin) state_.drag = TimelineDrag::kNone;
      select_pin(-1);
    }
    if (key_pressed(ImGuiKey_Home)) move_playhead_to(0);
    if (key_pressed(ImGuiKey_End)) move_playhead_to(input_.frame_count - 1);
    if (key_pressed(ImGuiKey_Escape) && !selection().empty()) {
      if (selection_dragging()) state_.drag = TimelineDrag::kNone;
      events_.selection_changed = true;
      events_.selection_finished = true;
      events_.selection = {};
    }
  }

  // A playhead that moved (playback) out of view pages the view to it; one
  // that stands still leaves the user's scrolling alone.
  void follow_playhead() {
    const double seconds = playhead_seconds();
    if (!state_.follow_playhead || state_.drag != TimelineDrag::kNone || seconds == state_.last_playhead_seconds) {
      return;
    }
    const double frame = std::floor(seconds * input_.fps + 1e-9);
    const TimelineView& view = state_.view;
    if (frame < view.first_frame() || frame >= view.first_frame() + view.visible_frames()) {
      state_.view.set_first_frame(frame);
    }
  }

  void hover() {
    const TimelineLayout& l = state_.layout;
    if (mouse_over_lanes() && io_.MousePos.y < l.scrollbar_top) events_.hovered_frame = frame_under_mouse();
  }

  void paint() const {
    const double track_width = state_.layout.lanes_right - state_.layout.lanes_left;
    const bool moving_pin = state_.drag == TimelineDrag::kPin && state_.drag_moved;
    const TimelineScene scene{input_,
                              state_,
                              style_,
                              selection(),
                              playhead_seconds(),
                              current_take(),
                              moving_pin ? state_.drag_pin_from : -1,
                              moving_pin ? state_.drag_pin_to : -1,
                              scrollbar_thumb(state_.view, track_width, kMinThumbWidth),
                              state_.drag == TimelineDrag::kScrollbar};
    paint_timeline(ImGui::GetWindowDrawList(), scene);
  }

  const TimelineInput& input_;
  TimelineState& state_;
  const TimelineStyle& style_;
  const ImGuiIO& io_;
  TimelineEvents events_;
  Region pressed_ = Region::kNone;
  int pressed_take_ = -1;
  Region right_clicked_ = Region::kNone;
  int right_clicked_take_ = -1;
};

}  // namespace

float timeline_height(const TimelineStyle& style, int lane_count) {
  return style.ruler_height + style.pin_lane_height + style.audio_lane_height +
         style.take_lane_height * static_cast<float>(std::max(lane_count, 0)) + style.scrollbar_height;
}

TimelineEvents draw_timeline(const char* id, const TimelineInput& input, TimelineState* state,
                             const TimelineStyle& style, ImVec2 size) {
  validate(input, state);
  if (size.y <= 0.0f) size.y = timeline_height(style, input.lane_count());
  TimelineEvents events;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  if (ImGui::BeginChild(id, size, false, flags)) events = TimelineFrame(input, state, style).run();
  ImGui::EndChild();
  return events;
}

}  // namespace c2g2::viewer
