#include "file_state.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace c2g2::test {
namespace fs = std::filesystem;

namespace {
bool read_all(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}
}  // namespace

FileSnapshot::FileSnapshot(fs::path path) : path_(std::move(path)) {
  if (!read_all(path_, bytes_)) throw std::runtime_error("FileSnapshot: cannot read " + path_.string());
}

bool FileSnapshot::unchanged() const {
  std::string now;
  return fs::is_regular_file(path_) && read_all(path_, now) && now == bytes_;
}

FolderSnapshot::FolderSnapshot(fs::path folder) : folder_(std::move(folder)), before_(names(folder_)) {}

std::set<std::string> FolderSnapshot::names(const fs::path& folder) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    out.insert(it->path().filename().string());
  return out;
}

std::set<std::string> FolderSnapshot::added() const {
  std::set<std::string> out;
  for (const std::string& name : names(folder_))
    if (!before_.count(name)) out.insert(name);
  return out;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("write_bytes: cannot write " + path.string());
}

}  // namespace c2g2::test
