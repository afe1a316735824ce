// Writes a file completely or not at all: data goes to a temporary file beside
// the target, which is renamed over it only after a successful flush.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace c2g2 {

void write_file_atomic(const std::string& path, const void* data, size_t size);
inline void write_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text.data(), text.size());
}

// Reads a whole file; `max_bytes` guards against absurd sizes.
std::string read_file(const std::string& path, uint64_t max_bytes);

}  // namespace c2g2
