#include "capi/capi_guard.h"

namespace c2g2::capi {
namespace {
thread_local std::string t_last_error;
}  // namespace

c2g2_status set_last_error(c2g2_status status, const std::string& message) {
  try {
    t_last_error = message;
  } catch (...) {
    t_last_error.clear();  // out of memory for the message itself: the status still tells
  }
  return status;
}

void require_range(int64_t value, int64_t low, int64_t high, const char* name) {
  if (value < low || value > high)
    fail(ErrorCode::kInvalidArgument, std::string(name) + " must be in [" + std::to_string(low) + ", " +
                                          std::to_string(high) + "], got " + std::to_string(value));
}

}  // namespace c2g2::capi

extern "C" {

C2G2_API const char* c2g2_last_error_message(void) { return c2g2::capi::t_last_error.c_str(); }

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
    default: return "unknown status";
  }
}

}  // extern "C"
