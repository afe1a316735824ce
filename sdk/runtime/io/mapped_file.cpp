#include "io/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace c2g2 {
namespace {

class MappedBytes final : public FileBytes {
 public:
  MappedBytes(void* mapping, size_t size) : mapping_(mapping) {
    data_ = static_cast<const uint8_t*>(mapping);
    size_ = size;
  }
  ~MappedBytes() override { ::munmap(mapping_, size_); }

 private:
  void* mapping_;
};

class OwnedBytes final : public FileBytes {
 public:
  explicit OwnedBytes(std::string bytes) : bytes_(std::move(bytes)) {
    data_ = reinterpret_cast<const uint8_t*>(bytes_.data());
    size_ = bytes_.size();
  }

 private:
  std::string bytes_;
};

// Closes the descriptor however the mapping goes; the mapping outlives it.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

}  // namespace

std::shared_ptr<const FileBytes> map_file(const std::string& path, uint64_t max_bytes) {
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) fail(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) fail(ErrorCode::kIo, path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(ErrorCode::kIo, path + ": is a directory, expected a file");
  if (!S_ISREG(st.st_mode)) fail(ErrorCode::kIo, path + ": is a device or special file, expected a regular file");
  if (static_cast<uint64_t>(st.st_size) > max_bytes)
    fail(ErrorCode::kInvalidArgument, path + ": file is " + std::to_string(st.st_size) +
                                          " bytes, more than the limit of " + std::to_string(max_bytes));
  if (st.st_size == 0) return own_bytes({});  // nothing to map
  const size_t size = static_cast<size_t>(st.st_size);
  void* mapping = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, file.fd, 0);
  if (mapping == MAP_FAILED)
    fail(errno == ENOMEM ? ErrorCode::kOutOfMemory : ErrorCode::kIo, path + ": cannot map: " + std::strerror(errno));
  // The whole file is about to be read: start reading it ahead now.
  // (MADV_SEQUENTIAL as well made cold loads slower here: 125 against 108 ms.)
  ::madvise(mapping, size, MADV_WILLNEED);
  return std::make_shared<MappedBytes>(mapping, size);
}

std::shared_ptr<const FileBytes> own_bytes(std::string bytes) { return std::make_shared<OwnedBytes>(std::move(bytes)); }

}  // namespace c2g2
