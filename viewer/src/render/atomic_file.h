// Whole-file writes that never leave a partial file behind.
#ifndef C2G2_VIEWER_RENDER_ATOMIC_FILE_H
#define C2G2_VIEWER_RENDER_ATOMIC_FILE_H

#include <cstddef>
#include <string>

namespace c2g2::viewer {

// Writes `size` bytes to a temporary file next to `path`, flushes it, then
// renames it over `path`. On any failure the temporary file is removed,
// `path` keeps its old content (or stays absent) and std::runtime_error names
// the path and the reason.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_ATOMIC_FILE_H
