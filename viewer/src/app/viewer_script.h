// Scripted viewer sessions (`c2g2-viewer --headless --script FILE --out DIR`):
// a JSON list of the actions a user takes in the UI — open, generate, select
// an interval, in-between, pin, choose a speaker, undo, export, screenshot,
// live mode — run in order against the same controller the UI drives. Format
// "c2g2-viewer-script" version 1; schema: assets_schema/viewer_script.schema.json.
#pragma once

#include <functional>
#include <string>

#include "app/viewer_controller.h"
#include "render/rgba_image.h"

namespace c2g2::viewer {

// Renders the whole UI at width × height (HeadlessUi::render).
using ScreenshotFn = std::function<RgbaImage(int width, int height)>;

// Runs every action of the script file. Paths to read are relative to the
// script's folder, paths to write relative to `out_dir` and inside it (an
// absolute path or one with `..` is refused). Throws
// std::runtime_error naming the script, the action's index and the problem
// ("demo.json: actions[3] (inbetween): select the frames ... first").
// `log` receives one line per action done.
void run_viewer_script(const std::string& script_path, const std::string& out_dir, ViewerController& controller,
                       const ScreenshotFn& screenshot, const std::function<void(const std::string&)>& log);

}  // namespace c2g2::viewer
