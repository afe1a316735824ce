// The viewer's Dear ImGui interface over a ViewerController: menus, the
// source / generation / take / pin / speaker / view / live mode panels, the
// 3D viewport and the timeline. It builds one frame's widgets (ImGui::NewFrame must have been
// called) and draws the viewport into its own render target on the way; the
// caller renders ImGui's draw data. The same code runs in a window and
// headless.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "app/viewer_controller.h"
#include "render/render_target.h"
#include "render/viewport_renderer.h"
#include "timeline/timeline_widget.h"

namespace c2g2::viewer {

class ViewerUi {
 public:
  // Needs a current GL context with loaded functions (for the renderer).
  explicit ViewerUi(ViewerController& controller);
  ~ViewerUi();

  // The widgets of one frame, filling the main viewport.
  void draw();
  // Whether the user asked to quit (File > Quit).
  bool quit_requested() const { return quit_requested_; }

 private:
  // A user action: errors go to the status line and an error popup.
  void act(const std::function<void()>& action);
  void menu_bar();
  void sources_panel();
  void generation_panel();
  void takes_panel();
  void pins_panel();
  void speaker_panel();
  void view_panel();
  void live_panel();
  void viewport();
  void timeline();
  void shortcuts();
  void path_popup();
  void error_popup();
  // Asks for a path in a popup, then calls `then` with it.
  void ask_path(const std::string& title, std::string initial, std::function<void(const std::string&)> then);

  ViewerController& controller_;
  ViewportRenderer renderer_;
  std::unique_ptr<RenderTarget> viewport_target_;
  uint64_t character_revision_ = ~uint64_t{0};
  bool frame_camera_ = true;
  TimelineState timeline_state_;
  uint64_t timeline_frames_ = ~uint64_t{0};

  struct PathRequest {
    std::string title, path;
    std::function<void(const std::string&)> then;
    bool open = false;
  } path_request_;
  std::string error_;
  bool show_error_ = false;
  bool quit_requested_ = false;

  // Pins panel fields.
  int64_t pin_frame_ = 0;
  int64_t pin_source_frame_ = 0;
  // Speaker panel fields.
  SpeakerChoice speaker_edit_;
  std::string rename_buffer_;
};

}  // namespace c2g2::viewer
