// What a bad-input test checks of the files around a refused run: that an
// existing output is byte-for-byte as it was and that a folder gained no file
// (no partial output, no leftover temporary).
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace c2g2::test {

// The bytes of a file, taken before the run and compared after it.
class FileSnapshot {
 public:
  explicit FileSnapshot(std::filesystem::path path);
  // True when the file still exists with the same bytes.
  bool unchanged() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string bytes_;
};

// The names in a folder, taken before the run; added() lists what is new.
class FolderSnapshot {
 public:
  explicit FolderSnapshot(std::filesystem::path folder);
  std::set<std::string> added() const;

 private:
  static std::set<std::string> names(const std::filesystem::path& folder);
  std::filesystem::path folder_;
  std::set<std::string> before_;
};

// Writes `bytes` to `path` (creating folders), for making hostile inputs.
void write_bytes(const std::filesystem::path& path, const std::string& bytes);

}  // namespace c2g2::test
