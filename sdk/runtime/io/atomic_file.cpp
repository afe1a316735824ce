#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace c2g2 {

void write_file_atomic(const std::string& path, const void* data, size_t size) {
  std::random_device rd;
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(rd());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(ErrorCode::kIo, path + ": cannot create file: " + std::strerror(errno));
  const bool ok = (size == 0 || std::fwrite(data, 1, size, f) == size) && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const int close_rc = std::fclose(f);
  if (!ok || close_rc != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    fail(ErrorCode::kIo, path + ": write failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    fail(ErrorCode::kIo, path + ": cannot move the finished file into place: " + why);
  }
}

std::string read_file(const std::string& path, uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(ErrorCode::kIo, path + ": is a directory, expected a file");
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
