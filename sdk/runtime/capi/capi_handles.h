// The C ABI's handles of sdk/include/c2g2/c2g2.h: thin wrappers over the
// engine's objects, each with a type tag that require_handle() checks.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "audio/waveform.h"
#include "c2g2/c2g2.h"
#include "engine/gesture_engine.h"
#include "motion/motion.h"
#include "sampler/generation_options.h"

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
  uint32_t tag = kTag;
  std::shared_ptr<const c2g2::GestureModel> model;
  c2g2::GenerationOptions options;  // `progress` and `threads` are set per run
  int32_t threads = -1;             // -1: the process setting (c2g2_set_compute_threads)
  std::optional<c2g2::Waveform> speech;
  c2g2_progress_fn progress = nullptr;
  void* progress_user_data = nullptr;
  std::atomic<bool> cancel_requested{false};
};

namespace c2g2::capi {

// A new motion handle owning `motion`; the caller stores it in an out-param.
c2g2_motion* new_motion_handle(Motion motion);

}  // namespace c2g2::capi
