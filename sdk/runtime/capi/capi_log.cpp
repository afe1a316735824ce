#include "capi/capi_log.h"

#include <cstdio>
#include <mutex>

#include "c2g2/c2g2.h"

namespace c2g2::capi {
namespace {

struct LogHook {
  std::mutex mutex;
  c2g2_log_fn callback = nullptr;
  void* user_data = nullptr;
};

LogHook& hook() {
  static LogHook h;
  return h;
}

}  // namespace

void log_message(int32_t level, const std::string& message) noexcept {
  c2g2_log_fn callback = nullptr;
  void* user_data = nullptr;
  {
    std::lock_guard<std::mutex> lock(hook().mutex);
    callback = hook().callback;
    user_data = hook().user_data;
  }
  if (callback) {
    callback(level, message.c_str(), user_data);
  } else if (level <= C2G2_LOG_WARNING) {
    std::fprintf(stderr, "c2g2: %s: %s\n", level == C2G2_LOG_ERROR ? "error" : "warning", message.c_str());
  }
}

}  // namespace c2g2::capi

extern "C" C2G2_API void c2g2_set_log_callback(c2g2_log_fn callback, void* user_data) {
  auto& h = c2g2::capi::hook();
  std::lock_guard<std::mutex> lock(h.mutex);
  h.callback = callback;
  h.user_data = callback ? user_data : nullptr;
}
