#include "test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

namespace c2g2::test {
namespace {

std::string existing_dir(const char* env_var, const char* fallback) {
  const char* value = std::getenv(env_var);
  if (!value || !*value) value = fallback;
  std::error_code ec;
  return std::filesystem::is_directory(value, ec) ? std::string(value) : std::string();
}

}  // namespace

std::string golden_dir() { return existing_dir("C2G2_GOLDEN_DIR", C2G2_DEFAULT_GOLDEN_DIR); }
std::string assets_dir() { return existing_dir("C2G2_ASSETS_DIR", C2G2_DEFAULT_ASSETS_DIR); }

std::string default_model_dir() { return C2G2_DEFAULT_MODEL_DIR; }

// Removes the directories handed out by temp_dir() when the test binary exits.
struct TempDirs {
  std::vector<std::filesystem::path> dirs;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
  }
};

std::string temp_dir(const std::string& tag) {
  static TempDirs registry;
  std::random_device rd;
  auto dir = std::filesystem::temp_directory_path() / ("c2g2_test_" + tag + "_" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  registry.dirs.push_back(dir);
  return dir.string();
}

}  // namespace c2g2::test
