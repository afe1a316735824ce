// c2g2-viewer: open speech, a character and a model; generate takes, scrub
// them on the timeline with the audio, in-between selected intervals, pin
// keyframes, preview speaker-conditioned real-length output, export.
//   c2g2-viewer [--session FILE | --audio FILE --character FILE --model DIR]
//   c2g2-viewer --headless --script FILE --out DIR   (no window: OSMesa)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "app/ui_frames.h"
#include "app/viewer_controller.h"
#include "app/viewer_script.h"
#include "context/gl_context.h"
#include "context/osmesa_context.h"

namespace {

struct Args {
  std::string session, audio, character, model, script, out, screenshot;
  bool headless = false;
  int threads = 0, width = 1280, height = 800;
  int64_t frames = 0;
};

// $C2G2_MODEL, else the default model of the source tree this was built from.
std::string default_model() {
  const char* env = std::getenv("C2G2_MODEL");
  return env && *env ? std::string(env) : std::string(C2G2_DEFAULT_MODEL_DIR);
}

void open_sources(c2g2::viewer::ViewerController& controller, const Args& a) {
  if (!a.session.empty()) return controller.load_session(a.session);
  controller.open_model(a.model.empty() ? default_model() : a.model);
  if (!a.character.empty()) controller.open_character(a.character);
  if (!a.audio.empty()) controller.open_audio(a.audio);
}

int run(const Args& a) {
  using namespace c2g2::viewer;
  ViewerController controller(a.threads);
  if (!a.headless) {
    open_sources(controller, a);
    run_window(controller, WindowRun{a.width, a.height, a.frames, a.screenshot});
    return 0;
  }
  OsmesaContext context;
  const GlInfo gl = activate_gl_context(context);
  std::fprintf(stderr, "c2g2-viewer: headless on %s\n", describe(gl).c_str());
  ImguiSession imgui;
  open_sources(controller, a);
  HeadlessUi ui(controller);
  run_viewer_script(
      a.script, a.out, controller, [&](int w, int h) { return ui.render(w, h); },
      [](const std::string& line) { std::fprintf(stderr, "c2g2-viewer: %s\n", line.c_str()); });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // OpenAL Soft logs to stderr when there is no sound device (CI, servers);
  // the viewer reports that itself in its View panel.
  setenv("ALSOFT_LOGLEVEL", "0", /*overwrite=*/0);
  CLI::App app{"c2g2-viewer: timeline editing, in-betweening and speaker preview of C2G2 gesture takes"};
  Args a;
  auto* session = app.add_option("--session", a.session, "A saved viewer session (.json)");
  app.add_option("--audio", a.audio, "Speech: WAV, FLAC or OGG")->excludes(session);
  app.add_option("--character", a.character, "Rigged glTF humanoid (default: the built-in mannequin)")->excludes(session);
  app.add_option("--model", a.model, "Model pack (default: the built-in model, or $C2G2_MODEL)")->excludes(session);
  app.add_option("--threads", a.threads, "Compute threads of each generation (default: all cores)")->check(CLI::Range(0, 1024));
  app.add_option("--width", a.width, "Window width")->check(CLI::Range(320, 8192));
  app.add_option("--height", a.height, "Window height")->check(CLI::Range(240, 8192));
  auto* frames = app.add_option("--frames", a.frames, "Close the window after this many frames")->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  app.add_option("--screenshot", a.screenshot, "With --frames: the last frame as a PNG")->needs(frames);
  auto* headless = app.add_flag("--headless", a.headless, "No window: run --script on an OSMesa context");
  app.add_option("--script", a.script, "Viewer script (.json) to run headless")->needs(headless);
  headless->excludes(frames);
  app.add_option("--out", a.out, "Folder for what the script writes")->needs(headless);
  CLI11_PARSE(app, argc, argv);
  if (a.headless && (a.script.empty() || a.out.empty())) {
    std::fprintf(stderr, "c2g2-viewer: --headless needs --script FILE and --out DIR\n");
    return 2;
  }
  try {
    return run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "c2g2-viewer: error: %s\n", e.what());
    return 1;
  }
}
