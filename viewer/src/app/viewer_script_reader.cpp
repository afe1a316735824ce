#include "app/viewer_script_reader.h"

#include <limits>
#include <map>
#include <stdexcept>

#include "document/precision_words.h"
#include "io/json_document.h"

namespace c2g2::viewer {
namespace {

using nlohmann::json;

enum class FieldType { kString, kInteger, kNumber, kNumberOrNull, kBoolean };

// The fields each action may have, besides "action", and their types.
const std::map<std::string, std::map<std::string, FieldType>>& action_fields() {
  using T = FieldType;
  static const std::map<std::string, std::map<std::string, FieldType>> fields = {
      {"open_model", {{"path", T::kString}}},
      {"open_audio", {{"path", T::kString}}},
      {"open_character", {{"path", T::kString}}},
      {"load_session", {{"path", T::kString}}},
      {"save_session", {{"path", T::kString}}},
      {"settings",
       {{"sampler", T::kString}, {"steps", T::kInteger}, {"seed", T::kInteger}, {"eta", T::kNumber},
        {"guidance", T::kNumberOrNull}, {"precision", T::kString}}},
      {"generate", {}},
      {"select", {{"begin", T::kInteger}, {"end", T::kInteger}}},
      {"inbetween", {}},
      {"pin", {{"frame", T::kInteger}, {"take", T::kString}, {"source_frame", T::kInteger}}},
      {"remove_pin", {{"frame", T::kInteger}}},
      {"pin_radius", {{"frames", T::kInteger}}},
      {"speaker", {{"kind", T::kString}, {"path", T::kString}, {"frame", T::kInteger}}},
      {"current_take", {{"take", T::kString}}},
      {"compare", {{"take", T::kString}}},
      {"undo", {}},
      {"redo", {}},
      {"playhead", {{"frame", T::kInteger}}},
      {"layout", {{"layout", T::kString}, {"real_length", T::kBoolean}, {"body_capsules", T::kBoolean}}},
      {"export", {{"path", T::kString}, {"take", T::kString}}},
      {"screenshot", {{"path", T::kString}, {"width", T::kInteger}, {"height", T::kInteger}}},
      {"live",
       {{"path", T::kString}, {"lookahead", T::kNumber}, {"hop", T::kInteger}, {"steps", T::kInteger},
        {"speed", T::kNumber}, {"screenshot", T::kString}, {"screenshot_at", T::kNumber}, {"width", T::kInteger},
        {"height", T::kInteger}, {"report", T::kString}}},
  };
  return fields;
}

void check_type(const std::string& key, const json& value, FieldType type) {
  switch (type) {
    case FieldType::kString:
      if (!value.is_string()) throw std::runtime_error(key + " must be a string");
      return;
    case FieldType::kInteger:
      if (!value.is_number_integer()) throw std::runtime_error(key + " must be an integer");
      return;
    case FieldType::kNumber:
      if (!value.is_number()) throw std::runtime_error(key + " must be a number");
      return;
    case FieldType::kNumberOrNull:
      if (!value.is_number() && !value.is_null()) throw std::runtime_error(key + " must be a number or null");
      return;
    case FieldType::kBoolean:
      if (!value.is_boolean()) throw std::runtime_error(key + " must be true or false");
      return;
  }
}

// A number field, when present, within [low, high].
void check_number_range(const json& action, const char* key, double low, double high, const char* range) {
  if (!action.contains(key)) return;
  const double value = action[key].get<double>();
  if (!(value >= low && value <= high)) throw std::runtime_error(std::string(key) + " must be a number " + range);
}

// The ranges the format fixes, whatever the viewer holds.
void check_fixed_ranges(const std::string& name, const json& action) {
  if (name == "live") {
    check_number_range(action, "lookahead", 0.0, kMaxLiveLookaheadSeconds, "in [0, 2] (seconds)");
    check_number_range(action, "speed", 1.0, kMaxLiveSpeed, "in [1, 64] (1: real time)");
    check_number_range(action, "screenshot_at", 0.0, std::numeric_limits<double>::max(), "of at least 0 (seconds)");
    return;
  }
  if (name != "settings") return;
  if (action.contains("sampler") && action["sampler"] != "ddim" && action["sampler"] != "ddpm")
    throw std::runtime_error("sampler must be ddim or ddpm, got '" + action["sampler"].get<std::string>() + "'");
  if (action.contains("precision") && !precision_of_word(action["precision"].get<std::string>()))
    throw std::runtime_error(std::string("precision must be ") + kPrecisionWords + ", got '" +
                             action["precision"].get<std::string>() + "'");
  check_number_range(action, "eta", 0.0, 1.0, "in [0, 1]");
  if (action.contains("guidance") && !action["guidance"].is_null() && !(action["guidance"].get<double>() >= 0.0))
    throw std::runtime_error("guidance must be a number of at least 0, or null (the model's own)");
}

ScriptAction read_action(const json& action, const std::string& where) {
  if (!action.is_object() || !action.contains("action") || !action["action"].is_string())
    throw std::runtime_error(where + ": each action is an object with an \"action\" name");
  const std::string name = action["action"].get<std::string>();
  const auto known = action_fields().find(name);
  if (known == action_fields().end()) throw std::runtime_error(where + ": unknown action '" + name + "'");
  try {
    for (const auto& [key, value] : action.items()) {
      if (key == "action") continue;
      const auto field = known->second.find(key);
      if (field == known->second.end()) throw std::runtime_error("unknown field '" + key + "'");
      check_type(key, value, field->second);
    }
    check_fixed_ranges(name, action);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + " (" + name + "): " + e.what());
  }
  return {name, action, where};
}

}  // namespace

std::vector<ScriptAction> read_viewer_script(const std::string& text, const std::string& script_path) {
  if (text.empty()) throw std::runtime_error(script_path + ": the script is empty");
  const json script = parse_json_document(text, script_path);
  if (!script.is_object() || !script.contains("format") || script["format"] != kViewerScriptFormat)
    throw std::runtime_error(script_path + ": not a viewer script (format must be \"" + kViewerScriptFormat + "\")");
  if (!script.contains("format_version") || script["format_version"] != 1)
    throw std::runtime_error(script_path + ": format_version must be 1");
  for (const auto& [key, value] : script.items())
    if (key != "format" && key != "format_version" && key != "actions" && key != "description")
      throw std::runtime_error(script_path + ": unknown field '" + key + "'");
  if (!script.contains("actions") || !script["actions"].is_array())
    throw std::runtime_error(script_path + ": actions must be a list");
  std::vector<ScriptAction> actions;
  const json& list = script["actions"];
  for (size_t i = 0; i < list.size(); ++i)
    actions.push_back(read_action(list[i], script_path + ": actions[" + std::to_string(i) + "]"));
  return actions;
}

}  // namespace c2g2::viewer
