#include "app/viewer_script.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "io/file_io.h"
#include "io/json_document.h"
#include "render/png_file.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kScriptFormat = "c2g2-viewer-script";
constexpr uint64_t kMaxScriptBytes = 4u << 20;

// The fields one action may have, besides "action".
const std::map<std::string, std::set<std::string>>& action_fields() {
  static const std::map<std::string, std::set<std::string>> fields = {
      {"open_model", {"path"}},
      {"open_audio", {"path"}},
      {"open_character", {"path"}},
      {"load_session", {"path"}},
      {"save_session", {"path"}},
      {"settings", {"sampler", "steps", "seed", "eta", "guidance"}},
      {"generate", {}},
      {"select", {"begin", "end"}},
      {"inbetween", {}},
      {"pin", {"frame", "take", "source_frame"}},
      {"remove_pin", {"frame"}},
      {"pin_radius", {"frames"}},
      {"speaker", {"kind", "path", "frame"}},
      {"current_take", {"take"}},
      {"compare", {"take"}},
      {"undo", {}},
      {"redo", {}},
      {"playhead", {"frame"}},
      {"layout", {"layout", "real_length"}},
      {"export", {"path", "take"}},
      {"screenshot", {"path", "width", "height"}},
  };
  return fields;
}

json read_script(const std::string& path) {
  const std::string text = read_file_limited(path, kMaxScriptBytes);
  if (text.empty()) throw std::runtime_error(path + ": the script is empty");
  return parse_json_document(text, path);
}

// One action's fields, read with checks whose messages the runner prefixes
// with the script and the action.
class Action {
 public:
  explicit Action(const json& j) : j_(j) {}
  std::string string(const char* key, const std::string& fallback = {}) const {
    if (!j_.contains(key)) return fallback;
    if (!j_[key].is_string()) throw std::runtime_error(std::string(key) + " must be a string");
    return j_[key].get<std::string>();
  }
  std::string required_string(const char* key) const {
    if (!j_.contains(key)) throw std::runtime_error(std::string(key) + " is missing");
    return string(key);
  }
  int64_t integer(const char* key, int64_t low, int64_t high) const {
    if (!j_.contains(key)) throw std::runtime_error(std::string(key) + " is missing");
    const json& v = j_[key];
    if (!v.is_number_integer()) throw std::runtime_error(std::string(key) + " must be an integer");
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
    if (a.has("sampler")) {
      const std::string s = a.string("sampler");
      if (s != "ddim" && s != "ddpm") throw std::runtime_error("sampler must be ddim or ddpm, got '" + s + "'");
      c.settings.sampler = s == "ddim" ? Sampler::kDdim : Sampler::kDdpm;
    }
    // Upper bounds are the model's: the run refuses what exceeds them, with the SDK's message.
    c.settings.steps = a.integer("steps", 0, INT64_MAX, c.settings.steps);
    c.settings.seed = uint64_t(a.integer("seed", 0, kMaxSeed, int64_t(c.settings.seed)));
    if (a.has("eta")) {
      const json& eta = a.raw("eta");
      if (!eta.is_number() || eta.get<double>() < 0.0 || eta.get<double>() > 1.0)
        throw std::runtime_error("eta must be a number in [0, 1]");
      c.settings.ddim_eta = eta.get<double>();
    }
    if (a.has("guidance")) {
      const json& g = a.raw("guidance");
      if (g.is_null()) c.settings.guidance_scale.reset();
      else if (!g.is_number() || !(g.get<double>() >= 0.0))
        throw std::runtime_error("guidance must be a number of at least 0, or null (the model's own)");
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
    if (a.has("real_length")) {
      if (!a.raw("real_length").is_boolean()) throw std::runtime_error("real_length must be true or false");
      c.view.real_length = a.raw("real_length").get<bool>();
    }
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
  const json script = read_script(script_path);
  if (!script.is_object() || !script.contains("format") || script["format"] != kScriptFormat)
    throw std::runtime_error(script_path + ": not a viewer script (format must be \"" + kScriptFormat + "\")");
  if (!script.contains("format_version") || script["format_version"] != 1)
    throw std::runtime_error(script_path + ": format_version must be 1");
  for (const auto& [key, value] : script.items())
    if (key != "format" && key != "format_version" && key != "actions" && key != "description")
      throw std::runtime_error(script_path + ": unknown field '" + key + "'");
  if (!script.contains("actions") || !script["actions"].is_array())
    throw std::runtime_error(script_path + ": actions must be a list");
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  const Paths paths{fs::absolute(script_path).parent_path(), fs::path(out_dir)};
  const json& actions = script["actions"];
  for (size_t i = 0; i < actions.size(); ++i) {
    const std::string where = script_path + ": actions[" + std::to_string(i) + "]";
    const json& j = actions[i];
    if (!j.is_object() || !j.contains("action") || !j["action"].is_string())
      throw std::runtime_error(where + ": each action is an object with an \"action\" name");
    const std::string name = j["action"].get<std::string>();
    const auto known = action_fields().find(name);
    if (known == action_fields().end()) throw std::runtime_error(where + ": unknown action '" + name + "'");
    for (const auto& [key, value] : j.items())
      if (key != "action" && !known->second.count(key))
        throw std::runtime_error(where + " (" + name + "): unknown field '" + key + "'");
    const std::string status_before = controller.status();
    try {
      run_action(name, Action(j), paths, controller, screenshot);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + " (" + name + "): " + e.what());
    }
    if (log) log(controller.status() != status_before ? name + ": " + controller.status() : name);
  }
}

}  // namespace c2g2::viewer
