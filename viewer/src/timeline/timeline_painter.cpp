#include "timeline/timeline_painter.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "timeline/ruler_ticks.h"

namespace c2g2::viewer {

namespace {

constexpr float kMinorTickLength = 4.0f;
constexpr float kMajorTickLength = 10.0f;
constexpr float kTextPadding = 3.0f;
constexpr float kIntervalInset = 4.0f;   // edited intervals sit inside their lane
constexpr float kPlayheadHead = 6.0f;    // half width of the playhead's triangle
constexpr float kTakeMarkerWidth = 4.0f;

struct Painter {
  ImDrawList* draw;
  const TimelineScene& scene;
  const TimelineLayout& layout;
  const TimelineView& view;
  const TimelineStyle& style;

  float frame_x(double frame) const { return layout.lanes_left + static_cast<float>(view.frame_to_pixel(frame)); }
  float take_lanes_bottom() const {
    return std::min(layout.scrollbar_top, layout.take_lane_top(scene.input.lane_count()));
  }
  float live_lane_top() const { return layout.take_lane_top(static_cast<int>(scene.input.takes.size())); }
  double last_visible_frame() const { return view.first_frame() + view.visible_frames(); }

  void ruler() const {
    const float top = layout.ruler_top;
    const float bottom = layout.pin_lane_top;
    draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom), style.ruler_background);
    const double fps = scene.input.fps;
    const RulerSpacing spacing = choose_ruler_spacing(view.pixels_per_frame(), fps);
    const float line_height = ImGui::GetTextLineHeight();
    char label[32];
    for (const RulerTick& tick : visible_ruler_ticks(view, spacing, fps)) {
      const float x = frame_x(static_cast<double>(tick.frame));
      if (!tick.major) {
        draw->AddLine(ImVec2(x, bottom - kMinorTickLength), ImVec2(x, bottom), style.tick_minor);
        continue;
      }
      draw->AddLine(ImVec2(x, bottom - kMajorTickLength), ImVec2(x, bottom), style.tick_major);
      // A faint grid line through the take lanes at each major tick.
      draw->AddLine(ImVec2(x, layout.take_lanes_top), ImVec2(x, take_lanes_bottom()), style.lane_separator);
      std::snprintf(label, sizeof label, "%" PRId64, tick.frame);
      draw->AddText(ImVec2(x + kTextPadding, top + 1.0f), style.text, label);
      if (tick.whole_second && top + 1.0f + 2.0f * line_height <= bottom + 1.0f) {
        const std::string seconds = format_ruler_seconds(std::llround(static_cast<double>(tick.frame) / fps));
        draw->AddText(ImVec2(x + kTextPadding, top + 1.0f + line_height - 2.0f), style.text_dim, seconds.c_str());
      }
    }
  }

  void pin_lane() const {
    const float top = layout.pin_lane_top;
    const float bottom = layout.audio_lane_top;
    draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom), style.lane_background);
    const float centre_y = 0.5f * (top + bottom);
    const float r = style.pin_radius;
    for (int64_t pin : scene.input.pin_frames) {
      const bool moving = pin == scene.moving_pin_from;
      const int64_t frame = moving ? scene.moving_pin_to : pin;
      const float x = frame_x(static_cast<double>(frame));
      if (x < layout.lanes_left - r || x > layout.lanes_right + r) continue;
      // A faint line through the take lanes, then the diamond.
      draw->AddLine(ImVec2(x, layout.take_lanes_top), ImVec2(x, take_lanes_bottom()), style.pin_line);
      const ImU32 colour = (pin == scene.state.selected_pin || moving) ? style.pin_selected : style.pin;
      draw->AddQuadFilled(ImVec2(x, centre_y - r), ImVec2(x + r, centre_y), ImVec2(x, centre_y + r),
                          ImVec2(x - r, centre_y), colour);
    }
  }

  void audio_lane() const {
    const float top = layout.audio_lane_top;
    const float bottom = layout.take_lanes_top;
    draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom), style.lane_background);
    const float centre_y = 0.5f * (top + bottom);
    const float half_height = 0.5f * (bottom - top) - 2.0f;
    draw->AddLine(ImVec2(layout.lanes_left, centre_y), ImVec2(layout.lanes_right, centre_y), style.waveform_axis);

    const WaveformSummary* waveform = scene.input.waveform;
    if (waveform != nullptr && !waveform->empty()) {
      // One column per pixel: O(1) work each, whatever the zoom.
      const double samples_per_pixel = waveform->sample_rate() / (scene.input.fps * view.pixels_per_frame());
      const double first_sample = view.first_frame() / scene.input.fps * waveform->sample_rate();
      const auto columns = static_cast<int>(std::ceil(view.width_pixels()));
      for (int column = 0; column < columns; ++column) {
        const auto begin = static_cast<int64_t>(std::floor(first_sample + column * samples_per_pixel));
        const auto end =
            std::max(begin + 1, static_cast<int64_t>(std::floor(first_sample + (column + 1) * samples_per_pixel)));
        if (begin >= waveform->sample_count()) break;
        const SampleRange range = waveform->column_range(begin, end);
        const float high = centre_y - std::clamp(range.max, -1.0f, 1.0f) * half_height;
        const float low = centre_y - std::clamp(range.min, -1.0f, 1.0f) * half_height;
        const float x = layout.lanes_left + static_cast<float>(column);
        draw->AddRectFilled(ImVec2(x, high), ImVec2(x + 1.0f, std::max(low, high + 1.0f)), style.waveform);
      }
    }

    const std::vector<int64_t>& onsets = scene.input.onset_frames;
    const auto first_onset =
        std::lower_bound(onsets.begin(), onsets.end(), static_cast<int64_t>(std::floor(view.first_frame())));
    for (auto onset = first_onset; onset != onsets.end() && static_cast<double>(*onset) <= last_visible_frame();
         ++onset) {
      const float x = frame_x(static_cast<double>(*onset));
      draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), style.onset);
    }
  }

  void take_lanes() const {
    const auto& takes = scene.input.takes;
    for (int take = 0; take < static_cast<int>(takes.size()); ++take) {
      const float top = layout.take_lane_top(take);
      const float bottom = top + layout.take_lane_height;
      if (top >= layout.scrollbar_top) break;
      const ImU32 background = take == scene.current_take ? style.current_take_background : style.lane_background;
      draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom), background);
      draw->AddLine(ImVec2(layout.lanes_left, bottom - 1.0f), ImVec2(layout.lanes_right, bottom - 1.0f),
                    style.lane_separator);
      for (const FrameInterval& interval : takes[take].edited_intervals) {
        if (interval.empty()) continue;
        const float left = std::max(frame_x(static_cast<double>(interval.begin)), layout.lanes_left - 1.0f);
        const float right = std::min(frame_x(static_cast<double>(interval.end)), layout.lanes_right + 1.0f);
        if (right <= left) continue;
        draw->AddRectFilled(ImVec2(left, top + kIntervalInset), ImVec2(right, bottom - kIntervalInset),
                            style.edited_interval, 2.0f);
      }
    }
  }

  // The live lane: computed frames, then the latency band up to the speech
  // received (also marked across the audio lane), then the strokes, and the
  // speech onsets as ticks at the foot of the audio lane.
  void live_lane() const {
    const TimelineLive& live = scene.input.live;
    if (!live.shown) return;
    const float top = live_lane_top();
    const float bottom = top + layout.take_lane_height;
    if (top >= layout.scrollbar_top) return;
    draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom), style.lane_background);
    const float ready_x = frame_x(static_cast<double>(live.frames_ready));
    const float received_x = frame_x(live.received_seconds * scene.input.fps);
    draw->AddRectFilled(ImVec2(frame_x(0.0), top + kIntervalInset), ImVec2(ready_x, bottom - kIntervalInset),
                        style.live_ready);
    if (received_x > ready_x)
      draw->AddRectFilled(ImVec2(ready_x, top + kIntervalInset), ImVec2(received_x, bottom - kIntervalInset),
                          style.live_latency);
    draw->AddLine(ImVec2(received_x, layout.audio_lane_top), ImVec2(received_x, bottom), style.live_received);
    const float r = style.pin_radius;
    for (double stroke : live.stroke_seconds) {
      const float x = frame_x(stroke * scene.input.fps);
      if (x < layout.lanes_left - r || x > layout.lanes_right + r) continue;
      draw->AddTriangleFilled(ImVec2(x - r, top + 1.0f), ImVec2(x + r, top + 1.0f), ImVec2(x, top + 1.0f + 2.0f * r),
                              style.live_stroke);
      draw->AddLine(ImVec2(x, top + 2.0f * r), ImVec2(x, bottom), style.live_stroke);
    }
    const float audio_bottom = layout.audio_lane_top + style.audio_lane_height;
    for (double onset : live.onset_seconds) {
      const float x = frame_x(onset * scene.input.fps);
      if (x < layout.lanes_left || x > layout.lanes_right) continue;
      draw->AddLine(ImVec2(x, audio_bottom - 2.0f * r), ImVec2(x, audio_bottom), style.live_onset, 2.0f);
    }
  }

  void selection() const {
    if (scene.selection.empty()) return;
    const float left = frame_x(static_cast<double>(scene.selection.begin));
    const float right = frame_x(static_cast<double>(scene.selection.end));
    const float bottom = take_lanes_bottom();
    draw->AddRectFilled(ImVec2(left, layout.ruler_top), ImVec2(right, layout.pin_lane_top), style.selection_fill);
    draw->AddRectFilled(ImVec2(left, layout.take_lanes_top), ImVec2(right, bottom), style.selection_fill);
    draw->AddLine(ImVec2(left, layout.ruler_top), ImVec2(left, bottom), style.selection_edge);
    draw->AddLine(ImVec2(right, layout.ruler_top), ImVec2(right, bottom), style.selection_edge);
  }

  void playhead() const {
    const float x = frame_x(scene.playhead_seconds * scene.input.fps);
    draw->AddLine(ImVec2(x, layout.ruler_top), ImVec2(x, take_lanes_bottom()), style.playhead, 1.5f);
    draw->AddTriangleFilled(ImVec2(x - kPlayheadHead, layout.ruler_top), ImVec2(x + kPlayheadHead, layout.ruler_top),
                            ImVec2(x, layout.ruler_top + kPlayheadHead * 1.5f), style.playhead);
  }

  void header_text(float top, ImU32 colour, const char* text) const {
    draw->AddText(ImVec2(layout.min.x + kTakeMarkerWidth + kTextPadding, top), colour, text);
  }

  void headers() const {
    const TimelineInput& input = scene.input;
    draw->AddRectFilled(layout.min, ImVec2(layout.lanes_left, layout.max.y), style.header_background);
    char text[96];
    const auto playhead_frame = static_cast<int64_t>(std::floor(scene.playhead_seconds * input.fps + 1e-9));
    std::snprintf(text, sizeof text, "frame %" PRId64 " / %" PRId64, playhead_frame, input.frame_count);
    header_text(layout.ruler_top + 1.0f, style.text, text);
    std::snprintf(text, sizeof text, "%.2f s  @%g fps", scene.playhead_seconds, input.fps);
    header_text(layout.ruler_top + ImGui::GetTextLineHeight() - 2.0f, style.text_dim, text);
    header_text(layout.pin_lane_top + 1.0f, style.text_dim, "Pins");
    const bool has_audio = input.waveform != nullptr && !input.waveform->empty();
    header_text(layout.audio_lane_top + 1.0f, has_audio ? style.text : style.text_dim,
                has_audio ? "Audio" : "No audio");

    for (int take = 0; take < static_cast<int>(input.takes.size()); ++take) {
      const float top = layout.take_lane_top(take);
      if (top >= layout.scrollbar_top) break;
      const float bottom = top + layout.take_lane_height;
      if (take == scene.current_take || take == input.compare_take) {
        const ImU32 marker = take == scene.current_take ? style.current_take_marker : style.compare_take_marker;
        draw->AddRectFilled(ImVec2(layout.min.x, top + 1.0f), ImVec2(layout.min.x + kTakeMarkerWidth, bottom - 1.0f),
                            marker);
      }
      const float text_top = top + 0.5f * (layout.take_lane_height - ImGui::GetTextLineHeight());
      float name_right = layout.lanes_left;
      if (take == input.compare_take) {
        // A badge at the right of the name column; the name is clipped before it.
        const char* badge = "cmp";
        const float badge_x = layout.lanes_left - ImGui::CalcTextSize(badge).x - kTextPadding;
        draw->AddText(ImVec2(badge_x, text_top), style.compare_take_marker, badge);
        name_right = badge_x - kTextPadding;
      }
      draw->PushClipRect(ImVec2(layout.min.x, top), ImVec2(name_right, bottom), true);
      header_text(text_top, take == scene.current_take ? style.text : style.text_dim, input.takes[take].name.c_str());
      draw->PopClipRect();
    }
    live_header();
  }

  void live_header() const {
    const TimelineLive& live = scene.input.live;
    const float top = live_lane_top();
    if (!live.shown || top >= layout.scrollbar_top) return;
    char text[64];
    if (std::isfinite(live.p95_latency_seconds))
      std::snprintf(text, sizeof text, "Live  p95 %.0f ms", live.p95_latency_seconds * 1000.0);
    else
      std::snprintf(text, sizeof text, "Live");
    header_text(top + 0.5f * (layout.take_lane_height - ImGui::GetTextLineHeight()), style.live_received, text);
  }

  void scrollbar() const {
    const float top = layout.scrollbar_top;
    const float bottom = layout.max.y;
    draw->AddRectFilled(ImVec2(layout.lanes_left, top), ImVec2(layout.lanes_right, bottom),
                        ImGui::GetColorU32(ImGuiCol_ScrollbarBg));
    const ImGuiCol thumb_colour = scene.thumb_active ? ImGuiCol_ScrollbarGrabActive : ImGuiCol_ScrollbarGrab;
    const float left = layout.lanes_left + static_cast<float>(scene.thumb.left);
    draw->AddRectFilled(ImVec2(left, top + 2.0f), ImVec2(left + static_cast<float>(scene.thumb.width), bottom - 2.0f),
                        ImGui::GetColorU32(thumb_colour), 0.5f * (bottom - top - 4.0f));
  }
};

}  // namespace

void paint_timeline(ImDrawList* draw, const TimelineScene& scene) {
  const TimelineLayout& layout = scene.state.layout;
  const Painter painter{draw, scene, layout, scene.state.view, scene.style};
  draw->AddRectFilled(layout.min, layout.max, scene.style.background);

  draw->PushClipRect(ImVec2(layout.lanes_left, layout.min.y), ImVec2(layout.lanes_right, layout.scrollbar_top), true);
  painter.take_lanes();
  painter.audio_lane();
  painter.live_lane();
  painter.ruler();  // its grid lines go over the lane backgrounds
  painter.pin_lane();
  painter.selection();
  painter.playhead();
  draw->PopClipRect();

  draw->PushClipRect(layout.min, ImVec2(layout.lanes_left, layout.max.y), true);
  painter.headers();
  draw->PopClipRect();

  draw->PushClipRect(ImVec2(layout.lanes_left, layout.scrollbar_top), layout.max, true);
  painter.scrollbar();
  draw->PopClipRect();
}

}  // namespace c2g2::viewer
