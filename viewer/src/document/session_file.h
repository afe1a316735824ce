// Session files (format "c2g2-viewer-session", version 1; normative schema:
// assets_schema/viewer_session.schema.json). The JSON holds the document with
// its paths relative to the session file; each take's motions lie beside it
// as .c2m files in "<session stem>.takes/", named by take id and content hash.
#pragma once

#include <string>

#include "document/document.h"

namespace c2g2::viewer {

constexpr const char* kSessionFormat = "c2g2-viewer-session";
constexpr int kSessionFormatVersion = 1;
// A session file larger than this is not one the viewer wrote.
constexpr uint64_t kMaxSessionFileBytes = uint64_t{64} << 20;

// "<dir>/<stem>.takes" for "<dir>/<stem>.<ext>".
std::string session_takes_folder(const std::string& session_path);

// Writes the take files first (each atomically, under new names), then the
// JSON atomically, and only then removes the take files the previous session
// used and this one does not: a failure at any point leaves the previous
// session loadable. Throws std::runtime_error naming the file and problem.
void save_session(const Document& document, const std::string& session_path);

// Reads and checks every field; throws std::runtime_error naming the file and
// field ("<file>: takes[2].settings.steps: ...") on any problem.
Document load_session(const std::string& session_path);

}  // namespace c2g2::viewer
