// Drives the real timeline widget through a bare Dear ImGui 1.86 context (no
// renderer, no window): mouse and keys are fed frame by frame and the
// returned events are checked, then applied the way the app applies them.
#include "timeline/timeline_widget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "timeline/timeline_scrollbar.h"

namespace c2g2::viewer {
namespace {

constexpr int kDeleteKey = 1;
constexpr int kHomeKey = 2;
constexpr int kEndKey = 3;
constexpr int kEscapeKey = 4;

// What the app does with the events: the document follows them.
void apply_events(TimelineInput& input, const TimelineEvents& events) {
  if (events.playhead_moved) input.playhead_seconds = events.playhead_seconds;
  if (events.selection_changed || events.selection_finished) input.selection = events.selection;
  if (events.take_chosen) input.current_take = events.take;
  std::vector<int64_t>& pins = input.pin_frames;
  if (events.pin_moved) {
    pins.erase(std::find(pins.begin(), pins.end(), events.pin_moved_from));
    pins.push_back(events.pin_moved_to);
  }
  if (events.pin_removed) pins.erase(std::find(pins.begin(), pins.end(), events.pin_removed_frame));
  if (events.pin_requested && !std::binary_search(pins.begin(), pins.end(), events.pin_request_frame)) {
    pins.push_back(events.pin_request_frame);
  }
  std::sort(pins.begin(), pins.end());
}

class HeadlessTimeline {
 public:
  HeadlessTimeline() {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1000.0f, 300.0f);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int width = 0;
    int height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(1)));
    io.KeyMap[ImGuiKey_Delete] = kDeleteKey;
    io.KeyMap[ImGuiKey_Home] = kHomeKey;
    io.KeyMap[ImGuiKey_End] = kEndKey;
    io.KeyMap[ImGuiKey_Escape] = kEscapeKey;

    input.frame_count = 600;  // 40 s at 15 fps
    input.fps = 15.0;
    input.takes = {{"take 1", {}}, {"take 2", {{100, 160}}}, {"take 3", {}}};
    input.current_take = 0;
    input.compare_take = 2;
    frame();  // lays the widget out and fits the view
  }
  ~HeadlessTimeline() { ImGui::DestroyContext(context_); }
  HeadlessTimeline(const HeadlessTimeline&) = delete;
  HeadlessTimeline& operator=(const HeadlessTimeline&) = delete;

  // One ImGui frame with the widget in a full-screen window; the events are
  // applied to `input` and returned.
  TimelineEvents frame() {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
    ImGui::Begin("host", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                      ImGuiWindowFlags_NoSavedSettings);
    const TimelineEvents events = draw_timeline("timeline", input, &state);
    ImGui::End();
    ImGui::Render();
    vertex_count = ImGui::GetDrawData()->TotalVtxCount;
    drew_something = vertex_count > 0;
    ImGuiIO& io = ImGui::GetIO();
    io.MouseWheel = 0.0f;
    io.MouseWheelH = 0.0f;
    apply_events(input, events);
    return events;
  }

  // Lane geometry from the last frame's layout.
  float x_of(double frame) const {
    return state.layout.lanes_left + static_cast<float>(state.view.frame_to_pixel(frame));
  }
  float ruler_y() const { return state.layout.ruler_top + 0.5f * (state.layout.pin_lane_top - state.layout.ruler_top); }
  float pins_y() const { return 0.5f * (state.layout.pin_lane_top + state.layout.audio_lane_top); }
  float audio_y() const { return 0.5f * (state.layout.audio_lane_top + state.layout.take_lanes_top); }
  float take_y(int take) const { return state.layout.take_lane_top(take) + 0.5f * state.layout.take_lane_height; }
  float scrollbar_y() const { return 0.5f * (state.layout.scrollbar_top + state.layout.max.y); }

  void zoom(double pixels_per_frame, double first_frame) {
    state.view.set_zoom_about(0.0, pixels_per_frame);
    state.view.set_first_frame(first_frame);
  }

  TimelineEvents move_to(float x, float y) {
    ImGui::GetIO().MousePos = ImVec2(x, y);
    return frame();
  }
  TimelineEvents button(int which, bool down) {
    ImGui::GetIO().MouseDown[which] = down;
    return frame();
  }
  // Hover, press, then release at the same place.
  std::vector<TimelineEvents> click(float x, float y, int which = 0) {
    return {move_to(x, y), button(which, true), button(which, false)};
  }
  // Press at `from`, move in steps to `to`, release there.
  std::vector<TimelineEvents> drag(ImVec2 from, ImVec2 to, int steps = 8) {
    std::vector<TimelineEvents> events;
    events.push_back(move_to(from.x, from.y));
    events.push_back(button(0, true));
    for (int i = 1; i <= steps; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(steps);
      events.push_back(move_to(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t));
    }
    events.push_back(button(0, false));
    return events;
  }
  TimelineEvents tap(int key) {
    ImGui::GetIO().KeysDown[key] = true;
    const TimelineEvents events = frame();
    ImGui::GetIO().KeysDown[key] = false;
    frame();
    return events;
  }
  TimelineEvents wheel(float notches, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.MouseWheel = notches;
    io.KeyShift = shift;
    const TimelineEvents events = frame();
    io.KeyShift = false;
    return events;
  }

  TimelineInput input;
  TimelineState state;
  int vertex_count = 0;
  bool drew_something = false;

 private:
  ImGuiContext* context_ = nullptr;
};

template <typename Predicate>
int count_events(const std::vector<TimelineEvents>& events, Predicate predicate) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), predicate));
}

TEST(TimelineWidget, FirstFrameFitsTheTimelineAndDraws) {
  HeadlessTimeline ui;
  EXPECT_TRUE(ui.drew_something);
  EXPECT_FALSE(ui.state.fit_requested);
  EXPECT_DOUBLE_EQ(ui.state.view.first_frame(), 0.0);
  EXPECT_NEAR(ui.state.view.frame_to_pixel(600.0), ui.state.view.width_pixels(), 1e-6);
  EXPECT_FLOAT_EQ(ui.state.layout.max.y - ui.state.layout.min.y, timeline_height(TimelineStyle(), 3));
}

TEST(TimelineWidget, DragInATakeLaneSelectsTheFramesItTouches) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.frame();
  const std::vector<TimelineEvents> events =
      ui.drag(ImVec2(ui.x_of(30.5), ui.take_y(1)), ImVec2(ui.x_of(45.5), ui.take_y(1)));
  const TimelineEvents& press = events[1];
  EXPECT_TRUE(press.take_chosen);
  EXPECT_EQ(press.take, 1);
  EXPECT_GT(count_events(events, [](const TimelineEvents& e) { return e.selection_changed; }), 1);
  const TimelineEvents& release = events.back();
  EXPECT_TRUE(release.selection_finished);
  EXPECT_EQ(release.selection, (FrameInterval{30, 46}));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 46}));
  EXPECT_EQ(ui.input.current_take, 1);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.selection_finished; }), 1);
}

TEST(TimelineWidget, BackwardDragSelectsTheSameFrames) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.frame();
  ui.drag(ImVec2(ui.x_of(45.5), ui.take_y(0)), ImVec2(ui.x_of(30.5), ui.take_y(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 46}));
}

TEST(TimelineWidget, ClickingATakeLaneChoosesItAndKeepsTheSelection) {
  HeadlessTimeline ui;
  ui.input.selection = {10, 20};
  const std::vector<TimelineEvents> events = ui.click(ui.x_of(300.5), ui.take_y(2));
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.take_chosen && e.take == 2; }), 1);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.selection_changed || e.selection_finished; }),
            0);
  EXPECT_EQ(ui.input.current_take, 2);
  EXPECT_EQ(ui.input.selection, (FrameInterval{10, 20}));
  // The lane's name column chooses too.
  ui.click(ui.state.layout.min.x + 10.0f, ui.take_y(1));
  EXPECT_EQ(ui.input.current_take, 1);
}

TEST(TimelineWidget, DraggingASelectionEdgeMovesOnlyThatEdge) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.input.selection = {30, 46};
  ui.frame();
  std::vector<TimelineEvents> events =
      ui.drag(ImVec2(ui.x_of(46.0), ui.take_y(0)), ImVec2(ui.x_of(50.2), ui.take_y(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 50}));
  EXPECT_TRUE(events.back().selection_finished);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.take_chosen; }), 0);
  events = ui.drag(ImVec2(ui.x_of(30.0), ui.take_y(0)), ImVec2(ui.x_of(24.9), ui.take_y(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{25, 50}));
  // An edge cannot pass the other one: the selection keeps one frame.
  ui.drag(ImVec2(ui.x_of(25.0), ui.take_y(0)), ImVec2(ui.x_of(80.0), ui.take_y(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{49, 50}));
}

TEST(TimelineWidget, WheelZoomKeepsTheFrameUnderTheCursor) {
  HeadlessTimeline ui;
  ui.zoom(2.0, 100.0);
  ui.frame();
  const float x = ui.state.layout.lanes_left + 333.0f;
  ui.move_to(x, ui.audio_y());
  const double frame_under_cursor = ui.state.view.pixel_to_frame(333.0);
  ui.wheel(1.0f);
  EXPECT_DOUBLE_EQ(ui.state.view.pixels_per_frame(), 2.0 * TimelineStyle().wheel_zoom_factor);
  EXPECT_NEAR(ui.state.view.pixel_to_frame(333.0), frame_under_cursor, 1e-4);
  ui.wheel(-2.0f);
  EXPECT_NEAR(ui.state.view.pixels_per_frame(), 2.0 / TimelineStyle().wheel_zoom_factor, 1e-9);
  EXPECT_NEAR(ui.state.view.pixel_to_frame(333.0), frame_under_cursor, 1e-4);
}

TEST(TimelineWidget, ShiftWheelAndHorizontalWheelScroll) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 100.0);
  ui.frame();
  ui.move_to(ui.x_of(150.0), ui.take_y(0));
  const double step = TimelineStyle().wheel_scroll_fraction * ui.state.view.width_pixels() / 4.0;
  ui.wheel(-1.0f, true);
  EXPECT_NEAR(ui.state.view.first_frame(), 100.0 + step, 1e-9);
  EXPECT_DOUBLE_EQ(ui.state.view.pixels_per_frame(), 4.0);
  ImGui::GetIO().MouseWheelH = 1.0f;
  ui.frame();
  EXPECT_NEAR(ui.state.view.first_frame(), 100.0, 1e-9);
}

TEST(TimelineWidget, WheelOutsideTheLanesDoesNothing) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 100.0);
  ui.frame();
  ui.move_to(ui.state.layout.min.x + 5.0f, ui.take_y(0));  // the names column
  ui.wheel(1.0f);
  EXPECT_DOUBLE_EQ(ui.state.view.pixels_per_frame(), 4.0);
}

TEST(TimelineWidget, RulerClickAndDragScrubThePlayhead) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.x_of(77.6), ui.ruler_y());
  ASSERT_TRUE(events[1].playhead_moved);
  EXPECT_DOUBLE_EQ(events[1].playhead_seconds, 77.0 / 15.0);
  EXPECT_DOUBLE_EQ(ui.input.playhead_seconds, 77.0 / 15.0);
  events = ui.drag(ImVec2(ui.x_of(80.5), ui.ruler_y()), ImVec2(ui.x_of(90.5), ui.ruler_y() + 200.0f));
  EXPECT_DOUBLE_EQ(ui.input.playhead_seconds, 90.0 / 15.0);  // the drag keeps scrubbing off the ruler
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.selection_changed || e.take_chosen; }), 0);
  // The audio lane scrubs too.
  ui.click(ui.x_of(120.2), ui.audio_y());
  EXPECT_DOUBLE_EQ(ui.input.playhead_seconds, 120.0 / 15.0);
}

TEST(TimelineWidget, RightClickRequestsAPinAtTheFrame) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.x_of(123.3), ui.take_y(1), 1);
  ASSERT_TRUE(events[1].pin_requested);
  EXPECT_EQ(events[1].pin_request_frame, 123);
  EXPECT_EQ(events[1].pin_request_take, 1);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.take_chosen || e.selection_changed; }), 0);
  events = ui.click(ui.x_of(140.9), ui.audio_y(), 1);
  ASSERT_TRUE(events[1].pin_requested);
  EXPECT_EQ(events[1].pin_request_frame, 140);
  EXPECT_EQ(events[1].pin_request_take, 0);  // the current take
  EXPECT_EQ(ui.input.pin_frames, (std::vector<int64_t>{123, 140}));
}

TEST(TimelineWidget, PinsAreSelectedMovedAndDeleted) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pin_frames = {50, 100};
  ui.frame();
  std::vector<TimelineEvents> events =
      ui.drag(ImVec2(ui.x_of(50.0) + 2.0f, ui.pins_y()), ImVec2(ui.x_of(60.0) + 2.0f, ui.pins_y()));
  EXPECT_TRUE(events[1].pin_selected);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.playhead_moved; }), 0);
  const TimelineEvents& release = events.back();
  ASSERT_TRUE(release.pin_moved);
  EXPECT_EQ(release.pin_moved_from, 50);
  EXPECT_EQ(release.pin_moved_to, 60);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.pin_moved; }), 1);
  EXPECT_EQ(ui.input.pin_frames, (std::vector<int64_t>{60, 100}));
  EXPECT_EQ(ui.state.selected_pin, 60);

  const TimelineEvents removed = ui.tap(kDeleteKey);
  ASSERT_TRUE(removed.pin_removed);
  EXPECT_EQ(removed.pin_removed_frame, 60);
  EXPECT_EQ(ui.input.pin_frames, (std::vector<int64_t>{100}));
  EXPECT_EQ(ui.state.selected_pin, -1);
  EXPECT_FALSE(ui.tap(kDeleteKey).pin_removed);  // nothing selected any more
}

TEST(TimelineWidget, APinIsNotDroppedOntoAnother) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pin_frames = {50, 100};
  ui.frame();
  const std::vector<TimelineEvents> events =
      ui.drag(ImVec2(ui.x_of(50.0), ui.pins_y()), ImVec2(ui.x_of(100.0), ui.pins_y()));
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.pin_moved; }), 0);
  EXPECT_EQ(ui.input.pin_frames, (std::vector<int64_t>{50, 100}));
}

TEST(TimelineWidget, ClickingAPinWithoutDraggingOnlySelectsIt) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pin_frames = {50, 100};
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.x_of(100.0) - 3.0f, ui.pins_y());
  EXPECT_EQ(ui.state.selected_pin, 100);
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.pin_moved || e.playhead_moved; }), 0);
  // Empty pin lane: deselects and scrubs.
  events = ui.click(ui.x_of(75.5), ui.pins_y());
  EXPECT_EQ(ui.state.selected_pin, -1);
  EXPECT_DOUBLE_EQ(ui.input.playhead_seconds, 75.0 / 15.0);
  // A pin the app removed is forgotten.
  ui.click(ui.x_of(50.0), ui.pins_y());
  ASSERT_EQ(ui.state.selected_pin, 50);
  ui.input.pin_frames = {100};
  EXPECT_TRUE(ui.frame().pin_selected);
  EXPECT_EQ(ui.state.selected_pin, -1);
}

TEST(TimelineWidget, HomeAndEndJumpAndScrollIntoView) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.click(ui.x_of(10.5), ui.ruler_y());  // gives the timeline focus
  TimelineEvents events = ui.tap(kEndKey);
  ASSERT_TRUE(events.playhead_moved);
  EXPECT_DOUBLE_EQ(events.playhead_seconds, 599.0 / 15.0);
  const TimelineView& view = ui.state.view;
  EXPECT_LE(view.first_frame(), 599.0);
  EXPECT_GE(view.first_frame() + view.visible_frames(), 600.0);
  events = ui.tap(kHomeKey);
  ASSERT_TRUE(events.playhead_moved);
  EXPECT_DOUBLE_EQ(events.playhead_seconds, 0.0);
  EXPECT_DOUBLE_EQ(view.first_frame(), 0.0);
}

TEST(TimelineWidget, KeysNeedFocus) {
  HeadlessTimeline ui;
  ui.input.playhead_seconds = 2.0;
  ui.frame();
  EXPECT_FALSE(ui.tap(kHomeKey).playhead_moved);
}

TEST(TimelineWidget, EscapeClearsTheSelection) {
  HeadlessTimeline ui;
  ui.input.selection = {10, 20};
  ui.click(ui.x_of(300.5), ui.take_y(0));
  const TimelineEvents events = ui.tap(kEscapeKey);
  EXPECT_TRUE(events.selection_changed);
  EXPECT_TRUE(events.selection_finished);
  EXPECT_TRUE(ui.input.selection.empty());
}

TEST(TimelineWidget, ScrollbarDragScrolls) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.frame();
  const TimelineLayout& layout = ui.state.layout;
  const double track = layout.lanes_right - layout.lanes_left;
  const ScrollbarThumb thumb = scrollbar_thumb(ui.state.view, track, 16.0);
  const float grab_x = layout.lanes_left + static_cast<float>(thumb.left + 0.5 * thumb.width);
  ui.drag(ImVec2(grab_x, ui.scrollbar_y()), ImVec2(grab_x + 100.0f, ui.scrollbar_y()));
  const double expected = first_frame_for_thumb(ui.state.view, track, 16.0, thumb.left + 100.0);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(ui.state.view.first_frame(), expected, 1e-6);
}

TEST(TimelineWidget, AMovingPlayheadPagesTheView) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.frame();
  const double visible = ui.state.view.visible_frames();
  ui.input.playhead_seconds = (visible + 10.0) / 15.0;  // playback went past the right edge
  ui.frame();
  EXPECT_LE(ui.state.view.first_frame(), visible + 10.0);
  EXPECT_GT(ui.state.view.first_frame() + ui.state.view.visible_frames(), visible + 10.0);
  // A playhead standing still leaves the user's scroll alone.
  ui.state.view.set_first_frame(0.0);
  ui.frame();
  EXPECT_DOUBLE_EQ(ui.state.view.first_frame(), 0.0);
}

TEST(TimelineWidget, ReportsTheHoveredFrame) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  EXPECT_EQ(ui.move_to(ui.x_of(88.4), ui.take_y(2)).hovered_frame, 88);
  EXPECT_EQ(ui.move_to(ui.state.layout.min.x + 3.0f, ui.take_y(2)).hovered_frame, -1);
}

TEST(TimelineWidget, InconsistentInputThrowsBeforeDrawing) {
  HeadlessTimeline ui;
  const TimelineInput good = ui.input;
  auto expect_throw = [&](TimelineInput bad) {
    ImGui::NewFrame();
    ImGui::Begin("host");
    EXPECT_THROW(draw_timeline("timeline", bad, &ui.state), std::runtime_error);
    ImGui::End();
    ImGui::Render();
  };
  TimelineInput bad = good;
  bad.current_take = 3;
  expect_throw(bad);
  bad = good;
  bad.compare_take = -2;
  expect_throw(bad);
  bad = good;
  bad.fps = 0.0;
  expect_throw(bad);
  bad = good;
  bad.pin_frames = {5, 5};
  expect_throw(bad);
  bad = good;
  bad.onset_frames = {9, 3};
  expect_throw(bad);
  bad = good;
  bad.selection = {590, 610};
  expect_throw(bad);
  bad = good;
  bad.playhead_seconds = std::nan("");
  expect_throw(bad);
  bad = good;
  bad.live.shown = true;
  bad.live.frames_ready = 601;
  expect_throw(bad);
  bad = good;
  bad.live.shown = true;
  bad.live.received_seconds = std::nan("");
  expect_throw(bad);
  ImGui::NewFrame();
  ImGui::Begin("host");
  EXPECT_THROW(draw_timeline("timeline", good, nullptr), std::runtime_error);
  ImGui::End();
  ImGui::Render();
  ui.frame();  // the context is still in order
  EXPECT_TRUE(ui.drew_something);
}

TEST(TimelineWidget, TheWaveformDrawsOneColumnPerPixel) {
  HeadlessTimeline ui;
  std::vector<float> samples(16000 * 40);  // as long as the 600 frames
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.5f * std::sin(0.05f * static_cast<float>(i));
  const WaveformSummary waveform(samples, 16000);
  const WaveformSummary one_sample(std::vector<float>{0.5f}, 16000);  // same header, at most one column
  const int columns = static_cast<int>(std::ceil(ui.state.view.width_pixels()));
  for (double ppf : {TimelineView::kMinPixelsPerFrame, 0.5, 4.0, TimelineView::kMaxPixelsPerFrame}) {
    ui.zoom(ppf, 100.0);
    ui.input.waveform = &one_sample;
    ui.frame();
    const int baseline = ui.vertex_count;
    ui.input.waveform = &waveform;
    ui.frame();
    // One filled rectangle (4 vertices) a column where there is audio.
    const double audio_pixels = (600.0 - ui.state.view.first_frame()) * ppf;
    const int expected_columns = std::min(columns, static_cast<int>(std::ceil(audio_pixels)));
    EXPECT_NEAR(ui.vertex_count - baseline, 4 * expected_columns, 8) << ppf;
  }
}

// Live mode's lane sits under the takes: it grows the natural height by a
// lane, draws a marker per stroke, and a press on it chooses no take and
// selects nothing.
TEST(TimelineWidget, TheLiveLaneDrawsItsStrokesAndTakesNoClicks) {
  HeadlessTimeline ui;
  ui.frame();
  const int without_live = ui.vertex_count;
  const float height_without = ui.state.layout.max.y - ui.state.layout.min.y;
  ui.input.live.shown = true;
  ui.input.live.frames_ready = 100;
  ui.input.live.received_seconds = 9.0;
  ui.input.live.p95_latency_seconds = 0.68;
  ui.frame();
  const int live_lane = ui.vertex_count;
  EXPECT_GT(live_lane, without_live);
  EXPECT_FLOAT_EQ(ui.state.layout.max.y - ui.state.layout.min.y - height_without, TimelineStyle().take_lane_height);
  EXPECT_EQ(ui.input.lane_count(), 4);
  ui.input.live.stroke_seconds = {1.0};
  ui.frame();
  const int one_stroke = ui.vertex_count - live_lane;
  EXPECT_GT(one_stroke, 0);
  ui.input.live.stroke_seconds = {1.0, 2.5, 4.0};
  ui.frame();
  EXPECT_EQ(ui.vertex_count - live_lane, 3 * one_stroke);  // a marker each

  const float live_y = ui.take_y(3);
  const auto events = ui.drag(ImVec2(ui.x_of(20), live_y), ImVec2(ui.x_of(60), live_y));
  EXPECT_EQ(count_events(events, [](const TimelineEvents& e) { return e.take_chosen || e.selection_changed; }), 0);
  EXPECT_EQ(ui.input.current_take, 0);
  EXPECT_TRUE(ui.input.selection.empty());
}

}  // namespace
}  // namespace c2g2::viewer
