// What every exported C function body goes through: the thread-local last
// error, the mapping of SDK exceptions onto status codes (no exception ever
// leaves the library) and the checks of handles and pointers that turn bad
// input into C2G2_INVALID_ARGUMENT with a message naming the argument.
#pragma once

#include <new>
#include <string>

#include "c2g2/c2g2.h"
#include "core/error.h"

namespace c2g2::capi {

// Records `message` as the calling thread's last error and returns `status`.
c2g2_status set_last_error(c2g2_status status, const std::string& message);

// Runs `body`; C2G2_OK when it returns, otherwise the status of what it threw
// (c2g2::Error by its code, std::bad_alloc as C2G2_OUT_OF_MEMORY, anything
// else as C2G2_INTERNAL) with its message recorded. `function` prefixes it.
template <class Body>
c2g2_status guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    return C2G2_OK;
  } catch (const Error& e) {
    return set_last_error(static_cast<c2g2_status>(e.code()), std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return set_last_error(C2G2_OUT_OF_MEMORY, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return set_last_error(C2G2_INTERNAL, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    return set_last_error(C2G2_INTERNAL, std::string(function) + ": internal error (unknown exception)");
  }
}

// Throws kInvalidArgument "<name> is NULL" for a null pointer.
template <class T>
T* require(T* pointer, const char* name) {
  if (!pointer) fail(ErrorCode::kInvalidArgument, std::string(name) + " is NULL");
  return pointer;
}

// A handle: not NULL and carrying its type's tag (a destroyed handle or one
// of another type is refused where it can be told apart).
template <class Handle>
Handle* require_handle(Handle* handle, const char* name) {
  require(handle, name);
  if (handle->tag != Handle::kTag)
    fail(ErrorCode::kInvalidArgument, std::string(name) + " is not a live " + Handle::kTypeName + " handle");
  return handle;
}

// Throws kInvalidArgument "<name> must be in [low, high], got value".
void require_range(int64_t value, int64_t low, int64_t high, const char* name);

// The shape of every property getter: checks the handle and the out-param
// (the message names the function, which has only one), then stores
// value(*handle) there.
template <class Handle, class T, class Value>
c2g2_status get_property(const char* function, const Handle* handle, const char* handle_name, T* out,
                         Value&& value) noexcept {
  return guarded(function, [&] {
    require_handle(handle, handle_name);
    require(out, "the out-parameter");
    *out = value(*handle);
  });
}

// The shape of every destroy function: NULL and handles of another type (or
// already destroyed) are ignored; the tag is cleared before the delete.
template <class Handle>
void destroy_handle(Handle* handle) noexcept {
  if (!handle || handle->tag != Handle::kTag) return;
  handle->tag = 0;
  delete handle;
}

}  // namespace c2g2::capi
