// What every exported C function body goes through: the thread-local last
// error, the mapping of SDK exceptions onto status codes (no exception ever
// leaves the library) and the checks of handles and pointers that turn bad
// input into C2G2_INVALID_ARGUMENT with a message naming the argument.
#pragma once

#include <cmath>
#include <exception>
#include <new>
#include <optional>
#include <string>

#include "c2g2/c2g2.h"
#include "core/error.h"

namespace c2g2::capi {

// Records "<function>: <message>" as the calling thread's last error and
// returns `status`. Never throws: when memory is too short for the message,
// a static one saying so takes its place.
c2g2_status set_last_error(c2g2_status status, const char* function, const char* message) noexcept;

// The status and message of an exception from outside the SDK (the standard
// library, libtorch): C2G2_OUT_OF_MEMORY for libtorch's failed allocations
// (c10::Error "DefaultCPUAllocator: can't allocate memory: ..." rather than
// std::bad_alloc), C2G2_INTERNAL otherwise; only the first line of the
// message (libtorch appends a backtrace).
c2g2_status set_foreign_error(const char* function, const std::exception& e) noexcept;

// Runs `body`; C2G2_OK when it returns, otherwise the status of what it threw
// (c2g2::Error by its code, std::bad_alloc and torch's allocation failure as
// C2G2_OUT_OF_MEMORY, anything else as C2G2_INTERNAL) with its message
// recorded. `function` prefixes it.
template <class Body>
c2g2_status guarded(const char* function, Body&& body) noexcept {
  try {
    body();
    return C2G2_OK;
  } catch (const Error& e) {
    return set_last_error(static_cast<c2g2_status>(e.code()), function, e.what());
  } catch (const std::bad_alloc&) {
    return set_last_error(C2G2_OUT_OF_MEMORY, function, "out of memory");
  } catch (const std::exception& e) {
    return set_foreign_error(function, e);
  } catch (...) {
    return set_last_error(C2G2_INTERNAL, function, "internal error (unknown exception)");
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

// The C ABI's "negative means the default" for a double option: empty for a
// negative value, kInvalidArgument naming `name` for NaN.
inline std::optional<double> unless_negative(double value, const char* name) {
  if (std::isnan(value)) fail(ErrorCode::kInvalidArgument, std::string(name) + " is NaN");
  if (value < 0.0) return std::nullopt;
  return value;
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
