#include "io/output_location.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace c2g2 {

namespace fs = std::filesystem;

void check_output_location(const std::string& path) {
  if (path.empty()) fail(ErrorCode::kInvalidArgument, "an output file name is empty");
  const fs::path target(path);
  if (!target.has_filename()) fail(ErrorCode::kIo, path + ": names a folder, expected a file");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(ErrorCode::kIo, path + ": is a folder, expected a file");
    if (!S_ISREG(st.st_mode)) fail(ErrorCode::kIo, path + ": is a device or special file; outputs must be regular files");
  }
  const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
  if (::stat(folder.c_str(), &st) != 0)
    fail(ErrorCode::kIo, path + ": the folder " + folder + " does not exist (" + std::strerror(errno) + ")");
  if (!S_ISDIR(st.st_mode)) fail(ErrorCode::kIo, path + ": " + folder + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    fail(ErrorCode::kIo, path + ": cannot write in the folder " + folder + ": " + std::strerror(errno));
}

void check_distinct_outputs(const std::vector<std::string>& paths) {
  std::vector<std::pair<fs::path, const std::string*>> seen;
  for (const std::string& path : paths) {
    if (path.empty()) continue;
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(fs::absolute(path), ec);
    const fs::path key = ec ? fs::absolute(path).lexically_normal() : resolved;
    for (const auto& [other_key, other] : seen)
      if (other_key == key)
        fail(ErrorCode::kInvalidArgument, *other + " and " + path + " name the same file; give each output its own path");
    seen.emplace_back(key, &path);
  }
}

}  // namespace c2g2
