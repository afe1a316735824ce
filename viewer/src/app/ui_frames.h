// Running the viewer's ImGui frames on a GL context: in a GLFW window until
// the user quits, or headless (OSMesa) for a fixed number of frames whose
// last one is read back as an image. Both share one ImGui + OpenGL3 backend
// setup, so a headless screenshot shows what the window shows.
#pragma once

#include <memory>
#include <string>

#include "app/viewer_controller.h"
#include "render/rgba_image.h"

namespace c2g2::viewer {

// ImGui's context and OpenGL3 backend for the life of a scope. The context
// must be current with loaded GL functions.
class ImguiSession {
 public:
  ImguiSession();
  ~ImguiSession();
  ImguiSession(const ImguiSession&) = delete;
  ImguiSession& operator=(const ImguiSession&) = delete;
};

struct WindowRun {
  int width = 1280;
  int height = 800;
  int64_t max_frames = 0;       // > 0: close after that many frames (smoke tests)
  std::string screenshot_path;  // with max_frames: the last frame as a PNG
};

// Opens a window and runs the UI until it is closed, File > Quit, or
// max_frames. Throws std::runtime_error when no window can be opened (no
// display).
void run_window(ViewerController& controller, const WindowRun& run);

// Renders `frames` UI frames of width × height headless (1/60 s apart, so
// layout settles) and returns the last one. Needs the ImguiSession's context.
class HeadlessUi {
 public:
  explicit HeadlessUi(ViewerController& controller);
  ~HeadlessUi();
  RgbaImage render(int width, int height, int frames = 3);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace c2g2::viewer
