#include "app/viewer_script.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "io/file_io.h"
#include "app/viewer_script_reader.h"
#include "document/precision_words.h"
#include "render/png_file.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One action's fields, whose types read_viewer_script has checked; the
// ranges that depend on what the viewer holds are checked here, with
// messages the runner prefixes with the script and the action.
class Action {
 public:
  explicit Action(const json& j) : j_(j) {}
  std::string string(const char* key, const std::string& fallback = {}) const {
    return j_.contains(key) ? j_[key].get<std::string>() : fallback;
  }
  std::string required_string(const char* key) const {
    if (!j_.contains(key)) throw std::runtime_error(std::string(key) + " is missing");
    return string(key);
  }
  int64_t integer(const char* key, int64_t low, int64_t high) const {
    if (!j_.contains(key)) throw std::runtime_error(std::string(key) + " is missing");
    const json& v = j_[key];
    const int64_t n = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX) ? INT64_MAX : v.get<int64_t>();
    if (n < low || n > high)
      throw std::runtime_error(std::string(key) + " must be in [" + std::to_string(low) + ", " + std::to_string(high) +
                               "], got " + std::to_string(n));
    return n;
  }
  int64_t integer(const char* key, int64_t low, int64_t high, int64_t fallback) const {
    return j_.contains(key) ? integer(key, low, high) : fallback;
  }
  bool has(const char* key) const { return j_.contains(key); }
  const json& raw(const char* key) const { return j_.at(key); }

 private:
  const json& j_;
};

TakeId take_named(const ViewerController& c, const std::string& name) {
  for (const Take& take : c.document().data().takes)
    if (take.name == name) return take.id;
  throw std::runtime_error("there is no take named '" + name + "'");
}

ViewportLayout layout_named(const std::string& name) {
  if (name == "character") return ViewportLayout::kCharacter;
  if (name == "stick_figure") return ViewportLayout::kStickFigure;
  if (name == "overlaid") return ViewportLayout::kOverlaid;
  if (name == "side_by_side") return ViewportLayout::kSideBySide;
  throw std::runtime_error("layout must be character, stick_figure, overlaid or side_by_side, got '" + name + "'");
}

SpeakerChoice::Kind speaker_kind_named(const std::string& name) {
  if (name == "none") return SpeakerChoice::Kind::kNone;
  if (name == "character") return SpeakerChoice::Kind::kCharacterBones;
  if (name == "motion_frame") return SpeakerChoice::Kind::kMotionFrame;
  if (name == "profile") return SpeakerChoice::Kind::kProfile;
  throw std::runtime_error("kind must be none, character, motion_frame or profile, got '" + name + "'");
}

struct Paths {
  fs::path input_dir, out_dir;
  std::string in(const std::string& p) const { return p.empty() || fs::path(p).is_absolute() ? p : (input_dir / p).string(); }
  // A script writes only under the output folder: no absolute path, no `..`.
  std::string out(const std::string& p) const {
    if (p.empty()) throw std::runtime_error("path is empty");
    const fs::path path(p);
    const bool climbs = std::any_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
    if (path.is_absolute() || climbs)
      throw std::runtime_error("path '" + p + "' must stay inside the output folder " + out_dir.string() +
                               " (no absolute path, no '..')");
    return (out_dir / path).string();
  }
};

void wait_for_run(ViewerController& c) {
  if (auto message = c.wait()) throw std::runtime_error(*message);
}

// Seconds a live line may run past its own length (at its speed) before the
// script gives up on it.
constexpr double kLiveOverrunSeconds = 120.0;

// What a live run measured, for tests and tools (docs/viewer.md).
json live_report(const ViewerController& c) {
  const LivePlayback& live = *c.live();
  const LiveStreamJob& job = live.job();
  const LiveStreamProgress& p = live.progress();
  const LatencySummary latency = live.latency();
  const Take* take = c.document().find_take(c.live_take());
  return {
      {"format", "c2g2-viewer-live-report"},
      {"format_version", 1},
      {"speech", c.document().data().audio_path},
      {"speech_seconds", job.duration_seconds()},
      {"settings",
       {{"lookahead_s", job.settings().lookahead_seconds},
        {"hop_frames", job.settings().hop_frames},
        {"steps", job.settings().steps},
        {"speed", job.settings().speed}}},
      {"latency_setting_ms", job.latency_setting_seconds() * 1000},
      {"latency_ms", {{"now", latency.now * 1000}, {"p50", latency.p50 * 1000}, {"p95", latency.p95 * 1000},
                      {"max", latency.max * 1000}}},
      {"playback_delay_ms", live.delay_seconds() * 1000},
      {"frames", p.frames_ready},
      {"line_frames", job.line_frames()},
      {"strokes", p.strokes},
      {"speech_onsets", p.onsets},
      {"underruns", live.underruns()},
      {"take", take ? json(take->name) : json(nullptr)},
      {"take_frames", take ? json(c.frame_count()) : json(nullptr)},
  };
}

// Live mode from its start until the playhead has played the line, polled
// as the UI polls it; the screenshot is taken once the speech clock passes
// `screenshot_at` (default: half the line).
void run_live(const Action& a, const Paths& paths, ViewerController& c, const ScreenshotFn& screenshot) {
  const std::string shot = a.has("screenshot") ? paths.out(a.string("screenshot")) : "";
  const std::string report = a.has("report") ? paths.out(a.string("report")) : "";
  const int width = int(a.integer("width", 64, 8192, 1280)), height = int(a.integer("height", 64, 8192, 800));
  if (a.has("path")) c.open_audio(paths.in(a.string("path")));
  LiveStreamSettings& s = c.live_settings;
  if (a.has("lookahead")) s.lookahead_seconds = a.raw("lookahead").get<double>();
  s.hop_frames = int32_t(a.integer("hop", 1, 30, s.hop_frames));
  s.steps = a.integer("steps", 1, INT64_MAX, s.steps);  // the stream refuses more than the model allows
  if (a.has("speed")) s.speed = a.raw("speed").get<double>();
  c.start_live();
  const double duration = c.live()->job().duration_seconds();
  const double shot_at = a.has("screenshot_at") ? a.raw("screenshot_at").get<double>() : duration / 2;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(duration / s.speed + kLiveOverrunSeconds);
  bool shot_taken = shot.empty();
  while (c.live_playing()) {
    if (auto error = c.update()) throw std::runtime_error(*error);
    if (!shot_taken && c.live()->progress().clock_seconds >= shot_at) {
      write_png_file(shot, screenshot(width, height));
      shot_taken = true;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      c.stop_live();
      throw std::runtime_error("the line did not finish streaming in time");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!c.live()) throw std::runtime_error(c.status());
  if (!shot_taken) write_png_file(shot, screenshot(width, height));  // screenshot_at lies past the line
  if (!report.empty()) write_file_atomic(report, live_report(c).dump(2) + "\n");
}

void run_action(const std::string& name, const Action& a, const Paths& paths, ViewerController& c,
                const ScreenshotFn& screenshot) {
  if (name == "open_model") return c.open_model(paths.in(a.required_string("path")));
  if (name == "open_audio") return c.open_audio(paths.in(a.required_string("path")));
  if (name == "open_character") return c.open_character(paths.in(a.string("path")));
  if (name == "load_session") return c.load_session(paths.in(a.required_string("path")));
  if (name == "save_session") return c.save_session(paths.out(a.required_string("path")));
  if (name == "settings") {
    if (a.has("sampler")) c.settings.sampler = a.string("sampler") == "ddim" ? Sampler::kDdim : Sampler::kDdpm;
    // Upper bounds are the model's: the run refuses what exceeds them, with the SDK's message.
    c.settings.steps = a.integer("steps", 0, INT64_MAX, c.settings.steps);
    c.settings.seed = uint64_t(a.integer("seed", 0, kMaxSeed, int64_t(c.settings.seed)));
    if (a.has("eta")) c.settings.ddim_eta = a.raw("eta").get<double>();
    if (a.has("guidance")) {
      const json& g = a.raw("guidance");
      if (g.is_null()) c.settings.guidance_scale.reset();
      else c.settings.guidance_scale = g.get<double>();
    }
    if (a.has("precision")) c.settings.precision = *precision_of_word(a.string("precision"));  // checked by the reader
    return;
  }
  if (name == "generate") {
    c.generate();
    return wait_for_run(c);
  }
  if (name == "select") {
    const int64_t begin = a.integer("begin", 0, c.frame_count() - 1);
    c.view.selection = {begin, a.integer("end", begin + 1, c.frame_count())};
    return;
  }
  if (name == "inbetween") {
    c.inbetween_selection();
    return wait_for_run(c);
  }
  if (name == "pin") {
    const int64_t frame = a.integer("frame", 0, c.frame_count() - 1);
    const TakeId take = a.has("take") ? take_named(c, a.string("take")) : c.document().data().current_take;
    if (take == kNoTake) throw std::runtime_error("there is no take to pin a pose of");
    return c.pin_take_pose(frame, take, a.integer("source_frame", 0, c.frame_count() - 1, frame));
  }
  if (name == "remove_pin") return c.remove_pin(a.integer("frame", 0, INT64_MAX));
  if (name == "pin_radius") return c.set_pin_radius(a.integer("frames", 0, INT64_MAX));  // 0: the model's default
  if (name == "speaker") {
    SpeakerChoice s;
    s.kind = speaker_kind_named(a.required_string("kind"));
    s.path = paths.in(a.string("path"));
    s.frame = a.integer("frame", 0, INT64_MAX, 0);
    return c.set_speaker(s);
  }
  if (name == "current_take") return c.set_current_take(take_named(c, a.required_string("take")));
  if (name == "compare") {
    const std::string take = a.string("take");
    return c.set_comparison_take(take.empty() ? kNoTake : take_named(c, take));
  }
  if (name == "undo") return c.undo();
  if (name == "redo") return c.redo();
  if (name == "playhead") return c.seek(double(a.integer("frame", 0, std::max<int64_t>(0, c.frame_count() - 1))) / c.fps());
  if (name == "layout") {
    c.view.layout = layout_named(a.required_string("layout"));
    if (a.has("real_length")) c.view.real_length = a.raw("real_length").get<bool>();
    if (a.has("body_capsules")) c.view.show_body_capsules = a.raw("body_capsules").get<bool>();
    return;
  }
  // Output paths are checked first, before a take is looked up or a frame drawn.
  if (name == "export") {
    const std::string path = paths.out(a.required_string("path"));
    const TakeId take = a.has("take") ? take_named(c, a.string("take")) : c.document().data().current_take;
    if (take == kNoTake) throw std::runtime_error("there is no take to export");
    return c.export_take(take, path);
  }
  if (name == "live") return run_live(a, paths, c, screenshot);
  if (name == "screenshot") {
    const std::string path = paths.out(a.required_string("path"));
    const int width = int(a.integer("width", 64, 8192, 1280)), height = int(a.integer("height", 64, 8192, 800));
    return write_png_file(path, screenshot(width, height));
  }
}

}  // namespace

void run_viewer_script(const std::string& script_path, const std::string& out_dir, ViewerController& controller,
                       const ScreenshotFn& screenshot, const std::function<void(const std::string&)>& log) {
  const std::vector<ScriptAction> actions =
      read_viewer_script(read_file_limited(script_path, kMaxViewerScriptBytes), script_path);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  const Paths paths{fs::absolute(script_path).parent_path(), fs::path(out_dir)};
  for (const ScriptAction& action : actions) {
    const std::string status_before = controller.status();
    try {
      run_action(action.name, Action(action.fields), paths, controller, screenshot);
    } catch (const std::exception& e) {
      throw std::runtime_error(action.where + " (" + action.name + "): " + e.what());
    }
    if (log) log(controller.status() != status_before ? action.name + ": " + controller.status() : action.name);
  }
}

}  // namespace c2g2::viewer
