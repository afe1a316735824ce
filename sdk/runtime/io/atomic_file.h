// Writes files completely or not at all: data goes to a temporary file beside
// each target, which is renamed over it only after a successful flush. A run
// that writes several files stages them all first and moves them into place
// only when every one was written, so a failure leaves every target as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace c2g2 {

// Files staged beside their targets; commit() moves them all into place.
// Whatever is still staged when the set is destroyed (a failed run) is
// removed, so no temporary is left behind.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  // Checks the location (check_output_location) and writes `data` to a
  // flushed temporary beside `path`. Throws kIo naming `path`.
  void stage(const std::string& path, const void* data, size_t size);
  void stage(const std::string& path, const std::string& bytes) { stage(path, bytes.data(), bytes.size()); }
  // Renames every staged file over its target, in the order staged.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // target, temporary
};

void write_file_atomic(const std::string& path, const void* data, size_t size);
inline void write_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text.data(), text.size());
}

// Reads a whole regular file (devices, pipes and folders are refused);
// `max_bytes` guards against absurd sizes.
std::string read_file(const std::string& path, uint64_t max_bytes);

}  // namespace c2g2
