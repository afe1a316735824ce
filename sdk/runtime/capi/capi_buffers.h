// The C ABI's "query the size, then fill" protocol for caller buffers:
// *written receives the element count; the data is copied only when `dst` is
// given, and a too small `capacity` is refused with nothing written.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "capi/capi_guard.h"

namespace c2g2::capi {

template <class T>
void copy_out(const T* values, size_t count, T* dst, size_t capacity, size_t* written, const char* what) {
  require(written, "written");
  if (dst && capacity < count)
    fail(ErrorCode::kInvalidArgument, std::string(what) + " needs " + std::to_string(count) +
                                          " elements, capacity is " + std::to_string(capacity));
  if (dst && count) std::memcpy(dst, values, count * sizeof(T));
  *written = count;
}

template <class T>
void copy_out(const std::vector<T>& values, T* dst, size_t capacity, size_t* written, const char* what) {
  copy_out(values.data(), values.size(), dst, capacity, written, what);
}

// Bytes (encoded files) into a void* buffer.
inline void copy_bytes_out(const std::string& bytes, void* dst, size_t capacity, size_t* written, const char* what) {
  copy_out(bytes.data(), bytes.size(), static_cast<char*>(dst), capacity, written, what);
}

}  // namespace c2g2::capi
