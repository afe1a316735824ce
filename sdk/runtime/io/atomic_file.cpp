#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "io/output_location.h"

namespace c2g2 {

StagedFiles::~StagedFiles() {
  for (const auto& entry : staged_) std::remove(entry.second.c_str());
}

void StagedFiles::stage(const std::string& path, const void* data, size_t size) {
  check_output_location(path);
  std::random_device rd;
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(rd());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(ErrorCode::kIo, path + ": cannot create file: " + std::strerror(errno));
  const bool ok = (size == 0 || std::fwrite(data, 1, size, f) == size) && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const std::string why = std::strerror(errno);
  const int close_rc = std::fclose(f);
  if (!ok || close_rc != 0) {
    std::remove(tmp.c_str());
    fail(ErrorCode::kIo, path + ": write failed: " + (ok ? std::string(std::strerror(errno)) : why));
  }
  staged_.emplace_back(path, tmp);
}

void StagedFiles::commit() {
  // Every file is already complete beside its target, so a rename can only
  // fail when the folder changed under the run; what is left is removed.
  while (!staged_.empty()) {
    const auto& [path, tmp] = staged_.front();
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      fail(ErrorCode::kIo, path + ": cannot move the finished file into place: " + std::strerror(errno));
    staged_.erase(staged_.begin());
  }
}

void write_file_atomic(const std::string& path, const void* data, size_t size) {
  StagedFiles file;
  file.stage(path, data, size);
  file.commit();
}

std::string read_file(const std::string& path, uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(ErrorCode::kIo, path + ": is a directory, expected a file");
  // A device or pipe has no size to check against the limit (/dev/zero never ends).
  if (!S_ISREG(st.st_mode)) fail(ErrorCode::kIo, path + ": is a device or special file, expected a regular file");
  if (static_cast<uint64_t>(st.st_size) > max_bytes)
    fail(ErrorCode::kInvalidArgument, path + ": file is " + std::to_string(st.st_size) +
                                          " bytes, more than the limit of " + std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
  std::string bytes(static_cast<size_t>(st.st_size), '\0');
  if (!bytes.empty() && !in.read(&bytes[0], static_cast<std::streamsize>(bytes.size())))
    fail(ErrorCode::kIo, path + ": read failed");
  return bytes;
}

}  // namespace c2g2
