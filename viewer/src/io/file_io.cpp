#include "io/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace c2g2::viewer {

void write_file_atomic(const std::string& path, const void* data, size_t size) {
  if (path.empty()) throw std::runtime_error("cannot write a file with an empty path");
  // The process id and a random number keep concurrent writers apart.
  const std::string temporary = path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(std::random_device{}());
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw std::runtime_error(path + ": cannot create the file: " + std::strerror(errno));
  const bool written = (size == 0 || std::fwrite(data, 1, size, file) == size) &&
                       std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const std::string write_error = std::strerror(errno);
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": writing failed: " + write_error);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move the finished file into place: " + why);
  }
}

std::string read_file_limited(const std::string& path, uint64_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw std::runtime_error(path + ": is a directory, expected a file");
  if (static_cast<uint64_t>(info.st_size) > max_bytes)
    throw std::runtime_error(path + ": the file is " + std::to_string(info.st_size) + " bytes, more than the limit of " +
                             std::to_string(max_bytes));
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::string bytes(static_cast<size_t>(info.st_size), '\0');
  const size_t read = bytes.empty() ? 0 : std::fread(&bytes[0], 1, bytes.size(), file);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed || read != bytes.size()) throw std::runtime_error(path + ": reading failed");
  return bytes;
}

}  // namespace c2g2::viewer
