// The reading half of session files (session_file.h): a session's JSON text
// into a document's data, every field checked. Take files are read through
// the function given, so the JSON reader has no dependence on how motions
// are loaded (the viewer reads them with the SDK; its fuzz harness skips them).
#pragma once

#include <functional>
#include <string>

#include "document/document.h"

namespace c2g2::viewer {

// The names save_session gives take files: "take-<...>.c2m".
constexpr const char* kTakeFilePrefix = "take-";
constexpr const char* kTakeFileExtension = ".c2m";
bool is_take_file_name(const std::string& file);

// Reads the motion of a take file, given its path; throws on failure.
using TakeFileReader = std::function<MotionHandle(const std::string& path)>;

// Throws std::runtime_error naming `session_path` and the field
// ("<file>: takes[2].settings.steps: ...") on any problem. Paths in the
// result are resolved from the session file's folder.
DocumentData read_session_data(const std::string& text, const std::string& session_path,
                               const TakeFileReader& read_take_file);

}  // namespace c2g2::viewer
