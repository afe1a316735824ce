#include "render/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace c2g2::viewer {

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
  if (path.empty()) throw std::runtime_error("cannot write a file with an empty path");
  // The process id keeps two writers of the same path from sharing a temporary.
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error(path + ": cannot create " + temporary + ": " + std::strerror(errno));
  }
  const bool written = std::fwrite(data, 1, size, file) == size;
  const int write_errno = errno;
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": writing " + std::to_string(size) + " bytes failed: " +
                             std::strerror(written ? errno : write_errno));
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot rename " + temporary + " into place: " + error.message());
  }
}

}  // namespace c2g2::viewer
