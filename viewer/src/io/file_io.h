// Whole-file reads with a size limit and writes that land completely or not at
// all (a temporary file beside the target, renamed over it once flushed).
#pragma once

#include <cstdint>
#include <string>

namespace c2g2::viewer {

// Throws std::runtime_error naming `path` and the reason; on failure the
// previous file at `path` (if any) is left as it was.
void write_file_atomic(const std::string& path, const void* data, size_t size);
inline void write_file_atomic(const std::string& path, const std::string& bytes) {
  write_file_atomic(path, bytes.data(), bytes.size());
}

// Throws naming `path` when it is missing, a directory, unreadable, or larger
// than `max_bytes`.
std::string read_file_limited(const std::string& path, uint64_t max_bytes);

}  // namespace c2g2::viewer
