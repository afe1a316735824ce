#include "app/viewer_script.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/file_io.h"
#include "app/viewer_script_reader.h"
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
    return;
  }
  // Output paths are checked first, before a take is looked up or a frame drawn.
  if (name == "export") {
    const std::string path = paths.out(a.required_string("path"));
    const TakeId take = a.has("take") ? take_named(c, a.string("take")) : c.document().data().current_take;
    if (take == kNoTake) throw std::runtime_error("there is no take to export");
    return c.export_take(take, path);
  }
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
