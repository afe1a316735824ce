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
void applyEvents(TimelineInput& input, const TimelineEvents& events) {
  if (events.playheadMoved) input.playheadSeconds = events.playheadSeconds;
  if (events.selectionChanged || events.selectionFinished) input.selection = events.selection;
  if (events.takeChosen) input.currentTake = events.take;
  std::vector<int64_t>& pins = input.pinFrames;
  if (events.pinMoved) {
    pins.erase(std::find(pins.begin(), pins.end(), events.pinMovedFrom));
    pins.push_back(events.pinMovedTo);
  }
  if (events.pinRemoved) pins.erase(std::find(pins.begin(), pins.end(), events.pinRemovedFrame));
  if (events.pinRequested && !std::binary_search(pins.begin(), pins.end(), events.pinRequestFrame)) {
    pins.push_back(events.pinRequestFrame);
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

    input.frameCount = 600;  // 40 s at 15 fps
    input.fps = 15.0;
    input.takes = {{"take 1", {}}, {"take 2", {{100, 160}}}, {"take 3", {}}};
    input.currentTake = 0;
    input.compareTake = 2;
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
    const TimelineEvents events = DrawTimeline("timeline", input, &state);
    ImGui::End();
    ImGui::Render();
    vertexCount = ImGui::GetDrawData()->TotalVtxCount;
    drewSomething = vertexCount > 0;
    ImGuiIO& io = ImGui::GetIO();
    io.MouseWheel = 0.0f;
    io.MouseWheelH = 0.0f;
    applyEvents(input, events);
    return events;
  }

  // Lane geometry from the last frame's layout.
  float xOf(double frame) const { return state.layout.lanesLeft + static_cast<float>(state.view.frameToPixel(frame)); }
  float rulerY() const { return state.layout.rulerTop + 0.5f * (state.layout.pinLaneTop - state.layout.rulerTop); }
  float pinsY() const { return 0.5f * (state.layout.pinLaneTop + state.layout.audioLaneTop); }
  float audioY() const { return 0.5f * (state.layout.audioLaneTop + state.layout.takeLanesTop); }
  float takeY(int take) const { return state.layout.takeLaneTop(take) + 0.5f * state.layout.takeLaneHeight; }
  float scrollbarY() const { return 0.5f * (state.layout.scrollbarTop + state.layout.max.y); }

  void zoom(double pixelsPerFrame, double firstFrame) {
    state.view.setZoomAbout(0.0, pixelsPerFrame);
    state.view.setFirstFrame(firstFrame);
  }

  TimelineEvents moveTo(float x, float y) {
    ImGui::GetIO().MousePos = ImVec2(x, y);
    return frame();
  }
  TimelineEvents button(int which, bool down) {
    ImGui::GetIO().MouseDown[which] = down;
    return frame();
  }
  // Hover, press, then release at the same place.
  std::vector<TimelineEvents> click(float x, float y, int which = 0) {
    return {moveTo(x, y), button(which, true), button(which, false)};
  }
  // Press at `from`, move in steps to `to`, release there.
  std::vector<TimelineEvents> drag(ImVec2 from, ImVec2 to, int steps = 8) {
    std::vector<TimelineEvents> events;
    events.push_back(moveTo(from.x, from.y));
    events.push_back(button(0, true));
    for (int i = 1; i <= steps; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(steps);
      events.push_back(moveTo(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t));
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
  int vertexCount = 0;
  bool drewSomething = false;

 private:
  ImGuiContext* context_ = nullptr;
};

template <typename Predicate>
int countEvents(const std::vector<TimelineEvents>& events, Predicate predicate) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), predicate));
}

TEST(TimelineWidget, FirstFrameFitsTheTimelineAndDraws) {
  HeadlessTimeline ui;
  EXPECT_TRUE(ui.drewSomething);
  EXPECT_FALSE(ui.state.fitRequested);
  EXPECT_DOUBLE_EQ(ui.state.view.firstFrame(), 0.0);
  EXPECT_NEAR(ui.state.view.frameToPixel(600.0), ui.state.view.widthPixels(), 1e-6);
  EXPECT_FLOAT_EQ(ui.state.layout.max.y - ui.state.layout.min.y, TimelineHeight(TimelineStyle(), 3));
}

TEST(TimelineWidget, DragInATakeLaneSelectsTheFramesItTouches) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.frame();
  const std::vector<TimelineEvents> events =
      ui.drag(ImVec2(ui.xOf(30.5), ui.takeY(1)), ImVec2(ui.xOf(45.5), ui.takeY(1)));
  const TimelineEvents& press = events[1];
  EXPECT_TRUE(press.takeChosen);
  EXPECT_EQ(press.take, 1);
  EXPECT_GT(countEvents(events, [](const TimelineEvents& e) { return e.selectionChanged; }), 1);
  const TimelineEvents& release = events.back();
  EXPECT_TRUE(release.selectionFinished);
  EXPECT_EQ(release.selection, (FrameInterval{30, 46}));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 46}));
  EXPECT_EQ(ui.input.currentTake, 1);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.selectionFinished; }), 1);
}

TEST(TimelineWidget, BackwardDragSelectsTheSameFrames) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.frame();
  ui.drag(ImVec2(ui.xOf(45.5), ui.takeY(0)), ImVec2(ui.xOf(30.5), ui.takeY(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 46}));
}

TEST(TimelineWidget, ClickingATakeLaneChoosesItAndKeepsTheSelection) {
  HeadlessTimeline ui;
  ui.input.selection = {10, 20};
  const std::vector<TimelineEvents> events = ui.click(ui.xOf(300.5), ui.takeY(2));
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.takeChosen && e.take == 2; }), 1);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.selectionChanged || e.selectionFinished; }),
            0);
  EXPECT_EQ(ui.input.currentTake, 2);
  EXPECT_EQ(ui.input.selection, (FrameInterval{10, 20}));
  // The lane's name column chooses too.
  ui.click(ui.state.layout.min.x + 10.0f, ui.takeY(1));
  EXPECT_EQ(ui.input.currentTake, 1);
}

TEST(TimelineWidget, DraggingASelectionEdgeMovesOnlyThatEdge) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 20.0);
  ui.input.selection = {30, 46};
  ui.frame();
  std::vector<TimelineEvents> events = ui.drag(ImVec2(ui.xOf(46.0), ui.takeY(0)), ImVec2(ui.xOf(50.2), ui.takeY(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{30, 50}));
  EXPECT_TRUE(events.back().selectionFinished);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.takeChosen; }), 0);
  events = ui.drag(ImVec2(ui.xOf(30.0), ui.takeY(0)), ImVec2(ui.xOf(24.9), ui.takeY(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{25, 50}));
  // An edge cannot pass the other one: the selection keeps one frame.
  ui.drag(ImVec2(ui.xOf(25.0), ui.takeY(0)), ImVec2(ui.xOf(80.0), ui.takeY(0)));
  EXPECT_EQ(ui.input.selection, (FrameInterval{49, 50}));
}

TEST(TimelineWidget, WheelZoomKeepsTheFrameUnderTheCursor) {
  HeadlessTimeline ui;
  ui.zoom(2.0, 100.0);
  ui.frame();
  const float x = ui.state.layout.lanesLeft + 333.0f;
  ui.moveTo(x, ui.audioY());
  const double frameUnderCursor = ui.state.view.pixelToFrame(333.0);
  ui.wheel(1.0f);
  EXPECT_DOUBLE_EQ(ui.state.view.pixelsPerFrame(), 2.0 * TimelineStyle().wheelZoomFactor);
  EXPECT_NEAR(ui.state.view.pixelToFrame(333.0), frameUnderCursor, 1e-4);
  ui.wheel(-2.0f);
  EXPECT_NEAR(ui.state.view.pixelsPerFrame(), 2.0 / TimelineStyle().wheelZoomFactor, 1e-9);
  EXPECT_NEAR(ui.state.view.pixelToFrame(333.0), frameUnderCursor, 1e-4);
}

TEST(TimelineWidget, ShiftWheelAndHorizontalWheelScroll) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 100.0);
  ui.frame();
  ui.moveTo(ui.xOf(150.0), ui.takeY(0));
  const double step = TimelineStyle().wheelScrollFraction * ui.state.view.widthPixels() / 4.0;
  ui.wheel(-1.0f, true);
  EXPECT_NEAR(ui.state.view.firstFrame(), 100.0 + step, 1e-9);
  EXPECT_DOUBLE_EQ(ui.state.view.pixelsPerFrame(), 4.0);
  ImGui::GetIO().MouseWheelH = 1.0f;
  ui.frame();
  EXPECT_NEAR(ui.state.view.firstFrame(), 100.0, 1e-9);
}

TEST(TimelineWidget, WheelOutsideTheLanesDoesNothing) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 100.0);
  ui.frame();
  ui.moveTo(ui.state.layout.min.x + 5.0f, ui.takeY(0));  // the names column
  ui.wheel(1.0f);
  EXPECT_DOUBLE_EQ(ui.state.view.pixelsPerFrame(), 4.0);
}

TEST(TimelineWidget, RulerClickAndDragScrubThePlayhead) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.xOf(77.6), ui.rulerY());
  ASSERT_TRUE(events[1].playheadMoved);
  EXPECT_DOUBLE_EQ(events[1].playheadSeconds, 77.0 / 15.0);
  EXPECT_DOUBLE_EQ(ui.input.playheadSeconds, 77.0 / 15.0);
  events = ui.drag(ImVec2(ui.xOf(80.5), ui.rulerY()), ImVec2(ui.xOf(90.5), ui.rulerY() + 200.0f));
  EXPECT_DOUBLE_EQ(ui.input.playheadSeconds, 90.0 / 15.0);  // the drag keeps scrubbing off the ruler
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.selectionChanged || e.takeChosen; }), 0);
  // The audio lane scrubs too.
  ui.click(ui.xOf(120.2), ui.audioY());
  EXPECT_DOUBLE_EQ(ui.input.playheadSeconds, 120.0 / 15.0);
}

TEST(TimelineWidget, RightClickRequestsAPinAtTheFrame) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.xOf(123.3), ui.takeY(1), 1);
  ASSERT_TRUE(events[1].pinRequested);
  EXPECT_EQ(events[1].pinRequestFrame, 123);
  EXPECT_EQ(events[1].pinRequestTake, 1);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.takeChosen || e.selectionChanged; }), 0);
  events = ui.click(ui.xOf(140.9), ui.audioY(), 1);
  ASSERT_TRUE(events[1].pinRequested);
  EXPECT_EQ(events[1].pinRequestFrame, 140);
  EXPECT_EQ(events[1].pinRequestTake, 0);  // the current take
  EXPECT_EQ(ui.input.pinFrames, (std::vector<int64_t>{123, 140}));
}

TEST(TimelineWidget, PinsAreSelectedMovedAndDeleted) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pinFrames = {50, 100};
  ui.frame();
  std::vector<TimelineEvents> events = ui.drag(ImVec2(ui.xOf(50.0) + 2.0f, ui.pinsY()), ImVec2(ui.xOf(60.0) + 2.0f, ui.pinsY()));
  EXPECT_TRUE(events[1].pinSelected);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.playheadMoved; }), 0);
  const TimelineEvents& release = events.back();
  ASSERT_TRUE(release.pinMoved);
  EXPECT_EQ(release.pinMovedFrom, 50);
  EXPECT_EQ(release.pinMovedTo, 60);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.pinMoved; }), 1);
  EXPECT_EQ(ui.input.pinFrames, (std::vector<int64_t>{60, 100}));
  EXPECT_EQ(ui.state.selectedPin, 60);

  const TimelineEvents removed = ui.tap(kDeleteKey);
  ASSERT_TRUE(removed.pinRemoved);
  EXPECT_EQ(removed.pinRemovedFrame, 60);
  EXPECT_EQ(ui.input.pinFrames, (std::vector<int64_t>{100}));
  EXPECT_EQ(ui.state.selectedPin, -1);
  EXPECT_FALSE(ui.tap(kDeleteKey).pinRemoved);  // nothing selected any more
}

TEST(TimelineWidget, APinIsNotDroppedOntoAnother) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pinFrames = {50, 100};
  ui.frame();
  const std::vector<TimelineEvents> events = ui.drag(ImVec2(ui.xOf(50.0), ui.pinsY()), ImVec2(ui.xOf(100.0), ui.pinsY()));
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.pinMoved; }), 0);
  EXPECT_EQ(ui.input.pinFrames, (std::vector<int64_t>{50, 100}));
}

TEST(TimelineWidget, ClickingAPinWithoutDraggingOnlySelectsIt) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.input.pinFrames = {50, 100};
  ui.frame();
  std::vector<TimelineEvents> events = ui.click(ui.xOf(100.0) - 3.0f, ui.pinsY());
  EXPECT_EQ(ui.state.selectedPin, 100);
  EXPECT_EQ(countEvents(events, [](const TimelineEvents& e) { return e.pinMoved || e.playheadMoved; }), 0);
  // Empty pin lane: deselects and scrubs.
  events = ui.click(ui.xOf(75.5), ui.pinsY());
  EXPECT_EQ(ui.state.selectedPin, -1);
  EXPECT_DOUBLE_EQ(ui.input.playheadSeconds, 75.0 / 15.0);
  // A pin the app removed is forgotten.
  ui.click(ui.xOf(50.0), ui.pinsY());
  ASSERT_EQ(ui.state.selectedPin, 50);
  ui.input.pinFrames = {100};
  EXPECT_TRUE(ui.frame().pinSelected);
  EXPECT_EQ(ui.state.selectedPin, -1);
}

TEST(TimelineWidget, HomeAndEndJumpAndScrollIntoView) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.click(ui.xOf(10.5), ui.rulerY());  // gives the timeline focus
  TimelineEvents events = ui.tap(kEndKey);
  ASSERT_TRUE(events.playheadMoved);
  EXPECT_DOUBLE_EQ(events.playheadSeconds, 599.0 / 15.0);
  const TimelineView& view = ui.state.view;
  EXPECT_LE(view.firstFrame(), 599.0);
  EXPECT_GE(view.firstFrame() + view.visibleFrames(), 600.0);
  events = ui.tap(kHomeKey);
  ASSERT_TRUE(events.playheadMoved);
  EXPECT_DOUBLE_EQ(events.playheadSeconds, 0.0);
  EXPECT_DOUBLE_EQ(view.firstFrame(), 0.0);
}

TEST(TimelineWidget, KeysNeedFocus) {
  HeadlessTimeline ui;
  ui.input.playheadSeconds = 2.0;
  ui.frame();
  EXPECT_FALSE(ui.tap(kHomeKey).playheadMoved);
}

TEST(TimelineWidget, EscapeClearsTheSelection) {
  HeadlessTimeline ui;
  ui.input.selection = {10, 20};
  ui.click(ui.xOf(300.5), ui.takeY(0));
  const TimelineEvents events = ui.tap(kEscapeKey);
  EXPECT_TRUE(events.selectionChanged);
  EXPECT_TRUE(events.selectionFinished);
  EXPECT_TRUE(ui.input.selection.empty());
}

TEST(TimelineWidget, ScrollbarDragScrolls) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.frame();
  const TimelineLayout& layout = ui.state.layout;
  const double track = layout.lanesRight - layout.lanesLeft;
  const ScrollbarThumb thumb = scrollbarThumb(ui.state.view, track, 16.0);
  const float grabX = layout.lanesLeft + static_cast<float>(thumb.left + 0.5 * thumb.width);
  ui.drag(ImVec2(grabX, ui.scrollbarY()), ImVec2(grabX + 100.0f, ui.scrollbarY()));
  const double expected = firstFrameForThumb(ui.state.view, track, 16.0, thumb.left + 100.0);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(ui.state.view.firstFrame(), expected, 1e-6);
}

TEST(TimelineWidget, AMovingPlayheadPagesTheView) {
  HeadlessTimeline ui;
  ui.zoom(8.0, 0.0);
  ui.frame();
  const double visible = ui.state.view.visibleFrames();
  ui.input.playheadSeconds = (visible + 10.0) / 15.0;  // playback went past the right edge
  ui.frame();
  EXPECT_LE(ui.state.view.firstFrame(), visible + 10.0);
  EXPECT_GT(ui.state.view.firstFrame() + ui.state.view.visibleFrames(), visible + 10.0);
  // A playhead standing still leaves the user's scroll alone.
  ui.state.view.setFirstFrame(0.0);
  ui.frame();
  EXPECT_DOUBLE_EQ(ui.state.view.firstFrame(), 0.0);
}

TEST(TimelineWidget, ReportsTheHoveredFrame) {
  HeadlessTimeline ui;
  ui.zoom(4.0, 50.0);
  ui.frame();
  EXPECT_EQ(ui.moveTo(ui.xOf(88.4), ui.takeY(2)).hoveredFrame, 88);
  EXPECT_EQ(ui.moveTo(ui.state.layout.min.x + 3.0f, ui.takeY(2)).hoveredFrame, -1);
}

TEST(TimelineWidget, InconsistentInputThrowsBeforeDrawing) {
  HeadlessTimeline ui;
  const TimelineInput good = ui.input;
  auto expectThrow = [&](TimelineInput bad) {
    ImGui::NewFrame();
    ImGui::Begin("host");
    EXPECT_THROW(DrawTimeline("timeline", bad, &ui.state), std::runtime_error);
    ImGui::End();
    ImGui::Render();
  };
  TimelineInput bad = good;
  bad.currentTake = 3;
  expectThrow(bad);
  bad = good;
  bad.compareTake = -2;
  expectThrow(bad);
  bad = good;
  bad.fps = 0.0;
  expectThrow(bad);
  bad = good;
  bad.pinFrames = {5, 5};
  expectThrow(bad);
  bad = good;
  bad.onsetFrames = {9, 3};
  expectThrow(bad);
  bad = good;
  bad.selection = {590, 610};
  expectThrow(bad);
  bad = good;
  bad.playheadSeconds = std::nan("");
  expectThrow(bad);
  ImGui::NewFrame();
  ImGui::Begin("host");
  EXPECT_THROW(DrawTimeline("timeline", good, nullptr), std::runtime_error);
  ImGui::End();
  ImGui::Render();
  ui.frame();  // the context is still in order
  EXPECT_TRUE(ui.drewSomething);
}

TEST(TimelineWidget, TheWaveformDrawsOneColumnPerPixel) {
  HeadlessTimeline ui;
  std::vector<float> samples(16000 * 40);  // as long as the 600 frames
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.5f * std::sin(0.05f * static_cast<float>(i));
  const WaveformSummary waveform(samples, 16000);
  const WaveformSummary oneSample(std::vector<float>{0.5f}, 16000);  // same header, at most one column
  const int columns = static_cast<int>(std::ceil(ui.state.view.widthPixels()));
  for (double ppf : {TimelineView::kMinPixelsPerFrame, 0.5, 4.0, TimelineView::kMaxPixelsPerFrame}) {
    ui.zoom(ppf, 100.0);
    ui.input.waveform = &oneSample;
    ui.frame();
    const int baseline = ui.vertexCount;
    ui.input.waveform = &waveform;
    ui.frame();
    // One filled rectangle (4 vertices) a column where there is audio.
    const double audioPixels = (600.0 - ui.state.view.firstFrame()) * ppf;
    const int expectedColumns = std::min(columns, static_cast<int>(std::ceil(audioPixels)));
    EXPECT_NEAR(ui.vertexCount - baseline, 4 * expectedColumns, 8) << ppf;
  }
}

}  // namespace
}  // namespace c2g2::viewer
