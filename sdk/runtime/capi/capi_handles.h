// The C ABI's handles of sdk/include/c2g2/c2g2.h: thin wrappers over the
// engine's objects (a session wraps a GestureSession), each with a type tag
// that require_handle() checks.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "c2g2/c2g2.h"
#include "engine/gesture_engine.h"
#include "engine/gesture_session.h"
#include "motion/motion.h"
#include "stream/gesture_stream.h"

struct c2g2_model {
  static constexpr uint32_t kTag = 0x6d6f646c;  // "modl"
  static constexpr const char* kTypeName = "c2g2_model";
  uint32_t tag = kTag;
  std::shared_ptr<const c2g2::GestureModel> model;
  std::string manifest_json;  // what c2g2_model_manifest_json hands out
};

struct c2g2_motion {
  static constexpr uint32_t kTag = 0x6d6f746e;  // "motn"
  static constexpr const char* kTypeName = "c2g2_motion";
  uint32_t tag = kTag;
  c2g2::Motion motion;
};

struct c2g2_session {
  static constexpr uint32_t kTag = 0x73657373;  // "sess"
  static constexpr const char* kTypeName = "c2g2_session";
  explicit c2g2_session(std::shared_ptr<const c2g2::GestureModel> model) : session(std::move(model)) {}
  uint32_t tag = kTag;
  c2g2::GestureSession session;
  c2g2_progress_fn progress = nullptr;
  void* progress_user_data = nullptr;
};

struct c2g2_stream {
  static constexpr uint32_t kTag = 0x7374726d;  // "strm"
  static constexpr const char* kTypeName = "c2g2_stream";
  c2g2_stream(std::shared_ptr<const c2g2::GestureModel> model, const c2g2::StreamOptions& options)
      : stream(std::move(model), options) {}
  uint32_t tag = kTag;
  c2g2::GestureStream stream;
};

namespace c2g2::capi {

// A new motion handle owning `motion`; the caller stores it in an out-param.
c2g2_motion* new_motion_handle(Motion motion);

}  // namespace c2g2::capi
