// The process-wide log hook of the C ABI (c2g2_set_log_callback).
#pragma once

#include <cstdint>
#include <string>

namespace c2g2::capi {

// To the user's callback, or to stderr (warnings and errors) by default.
// Never throws.
void log_message(int32_t level, const std::string& message) noexcept;

}  // namespace c2g2::capi
