// A file's bytes, read in place: a read-only private mapping (mmap) instead of
// a copy into the heap, so a large model is neither copied nor held twice
// while it is unpacked. The pages come from the page cache on first touch
// (a warm file costs no read). The same checks as read_file (atomic_file.h):
// a regular file, within max_bytes. The mapping lives while the object does;
// a file truncated by another process while it is mapped is outside what the
// library guards against.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace c2g2 {

class FileBytes {
 public:
  virtual ~FileBytes() = default;
  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }

 protected:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

// Throws kIo (missing, unreadable, a directory or device), kInvalidArgument
// (over max_bytes) or kOutOfMemory (no address space left to map it), naming
// `path`.
std::shared_ptr<const FileBytes> map_file(const std::string& path, uint64_t max_bytes);
// Bytes already in memory, kept by the object.
std::shared_ptr<const FileBytes> own_bytes(std::string bytes);

}  // namespace c2g2
