// The reading half of viewer scripts (viewer_script.h): the script's text into
// its list of actions, with every rule that does not depend on the viewer's
// state checked before the first action runs (format, version, action names,
// their fields, each field's type, the ranges fixed by the format).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace c2g2::viewer {

constexpr const char* kViewerScriptFormat = "c2g2-viewer-script";
// A script larger than this is not one a person or a tool wrote for the viewer.
constexpr uint64_t kMaxViewerScriptBytes = uint64_t{4} << 20;

// The live action's bounds that do not depend on the model: the look-ahead
// of a stream is at most 2 s (less the hop, which the stream checks), and a
// line runs at most this many times faster than real time.
constexpr double kMaxLiveLookaheadSeconds = 2.0;
constexpr double kMaxLiveSpeed = 64.0;

struct ScriptAction {
  std::string name;      // "open_model", "generate", ...
  nlohmann::json fields; // the action's object; every field known and of its type
  std::string where;     // "<script>: actions[3]" for messages
};

// Throws std::runtime_error naming `script_path`, the action's index and the
// problem ("demo.json: actions[3] (select): begin must be an integer").
std::vector<ScriptAction> read_viewer_script(const std::string& text, const std::string& script_path);

}  // namespace c2g2::viewer
