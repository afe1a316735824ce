// The C ABI's growing structs (c2g2.h, GROWING STRUCTS): the sizes the
// library takes for each, and reading a caller's struct of any of them.
#pragma once

#include <cstdint>
#include <cstring>

#include "capi/capi_guard.h"

namespace c2g2::capi {

struct StructLayout {
  const char* name;
  size_t min_size;  // an older program's smallest struct
  size_t size;      // this library's
};

// The layout of C2G2_STRUCT_* `id`; kInvalidArgument for an id it does not know.
const StructLayout& struct_layout(int32_t id);

// Throws kInvalidArgument naming `argument` unless struct `id` may be
// `struct_size` bytes.
void require_struct_size(size_t struct_size, int32_t id, const char* argument);

// `defaults` with the fields a caller's (possibly older, smaller) struct
// covers taken from it.
template <class T>
T read_struct(const T& given, T defaults, int32_t id, const char* argument) {
  require_struct_size(given.struct_size, id, argument);
  std::memcpy(static_cast<void*>(&defaults), &given, given.struct_size);
  defaults.struct_size = sizeof(T);
  return defaults;
}

// Writes the fields of `value` that the caller's struct (`out`, its
// struct_size set) covers; its struct_size stays as the caller set it.
template <class T>
void write_struct(T* out, const T& value, int32_t id, const char* argument) {
  require(out, argument);
  const uint32_t size = out->struct_size;
  require_struct_size(size, id, argument);
  std::memcpy(static_cast<void*>(out), &value, size);
  out->struct_size = size;
}

}  // namespace c2g2::capi
