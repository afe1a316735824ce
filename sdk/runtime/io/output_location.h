// Checks of where an output will go, made before any expensive work so that a
// run refused for its output location is refused at once.
#pragma once

#include <string>
#include <vector>

namespace c2g2 {

// The folder of `path` exists and is a folder this process may write in, and
// `path` itself, when it exists, is a regular file (not a folder, device, pipe
// or socket). Throws kIo naming `path` and the problem.
void check_output_location(const std::string& path);

// Throws kInvalidArgument naming both when two of `paths` (empty ones are
// skipped) are the same file, compared after resolving `.`, `..` and links.
void check_distinct_outputs(const std::vector<std::string>& paths);

}  // namespace c2g2
