#include "capi/capi_guard.h"

#include <cstring>

namespace c2g2::capi {
namespace {
thread_local std::string t_last_error;
// Set instead of t_last_error when the message could not be stored.
thread_local const char* t_static_error = nullptr;

// Stores "<function>: <prefix><message, up to `length` bytes>".
c2g2_status record(c2g2_status status, const char* function, const char* prefix, const char* message,
                   size_t length) noexcept {
  try {
    t_last_error.assign(function).append(": ").append(prefix).append(message, length);
    t_static_error = nullptr;
  } catch (...) {
    t_static_error = "out of memory (the error message could not be stored)";
  }
  return status;
}
}  // namespace

c2g2_status set_last_error(c2g2_status status, const char* function, const char* message) noexcept {
  return record(status, function, "", message, std::strlen(message));
}

c2g2_status set_foreign_error(const char* function, const std::exception& e) noexcept {
  const char* message = e.what();
  const char* line_end = std::strchr(message, '\n');
  const size_t length = line_end ? size_t(line_end - message) : std::strlen(message);
  if (std::strstr(message, "can't allocate memory"))
    return record(C2G2_OUT_OF_MEMORY, function, "out of memory: ", message, length);
  return record(C2G2_INTERNAL, function, "internal error: ", message, length);
}

void require_range(int64_t value, int64_t low, int64_t high, const char* name) {
  if (value < low || value > high)
    fail(ErrorCode::kInvalidArgument, std::string(name) + " must be in [" + std::to_string(low) + ", " +
                                          std::to_string(high) + "], got " + std::to_string(value));
}

}  // namespace c2g2::capi

extern "C" {

C2G2_API const char* c2g2_last_error_message(void) {
  return c2g2::capi::t_static_error ? c2g2::capi::t_static_error : c2g2::capi::t_last_error.c_str();
}

C2G2_API const char* c2g2_status_string(c2g2_status status) {
  switch (status) {
    case C2G2_OK: return "ok";
    case C2G2_INVALID_ARGUMENT: return "invalid argument";
    case C2G2_IO: return "input/output error";
    case C2G2_PARSE: return "malformed input";
    case C2G2_MODEL_INCOMPATIBLE: return "model incompatible";
    case C2G2_OUT_OF_MEMORY: return "out of memory";
    case C2G2_CANCELLED: return "cancelled";
    case C2G2_INTERNAL: return "internal error";
    case C2G2_NOT_READY: return "not ready";
    default: return "unknown status";
  }
}

}  // extern "C"
