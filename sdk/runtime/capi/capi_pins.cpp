// c2g2_session_*pin*: keyframe pins, kept by the session in frame order and
// handed to every run (sampler/keyframe_pins.h does the pinning).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

void require_pin_frame(int64_t frame) {
  require_range(frame, 0, Motion::kMaxFrames - 1, "frame");
}

// Checked here, where the caller can still be told which argument is wrong;
// whether the frame lies inside the take is checked by the run.
void store_pin(c2g2_session* session, int64_t frame, std::vector<float> pose) {
  const size_t pose_dim = static_cast<size_t>(session->model->manifest().pose_dim);
  if (pose.size() != pose_dim)
    fail(ErrorCode::kInvalidArgument, "a pin needs pose_dim = " + std::to_string(pose_dim) + " values, got " +
                                          std::to_string(pose.size()));
  for (size_t b = 0; b < pose.size(); b += 3) {
    const double length = std::sqrt(double(pose[b]) * pose[b] + double(pose[b + 1]) * pose[b + 1] +
                                    double(pose[b + 2]) * pose[b + 2]);
    if (!std::isfinite(length) || length < 1e-6)
      fail(ErrorCode::kInvalidArgument, "the pin's bone " + std::to_string(b / 3) + " is zero, NaN or Inf");
  }
  auto& pins = session->options.pins;
  auto at = std::lower_bound(pins.begin(), pins.end(), frame,
                             [](const KeyframePin& pin, int64_t f) { return pin.frame < f; });
  if (at != pins.end() && at->frame == frame)
    at->pose = std::move(pose);
  else
    pins.insert(at, KeyframePin{frame, std::move(pose)});
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_session_set_pin(c2g2_session* session, int64_t frame, const float* dirs, size_t count) {
  return guarded("c2g2_session_set_pin", [&] {
    require_handle(session, "session");
    require_pin_frame(frame);
    require(dirs, "dirs");
    store_pin(session, frame, std::vector<float>(dirs, dirs + count));
  });
}

C2G2_API c2g2_status c2g2_session_set_pin_from_motion(c2g2_session* session, int64_t frame, const c2g2_motion* motion,
                                                      int64_t motion_frame) {
  return guarded("c2g2_session_set_pin_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    require_pin_frame(frame);
    const Motion& m = motion->motion;
    if (m.representation != DirRepresentation::kUnit || m.skeleton != session->model->skeleton())
      fail(ErrorCode::kInvalidArgument, "a pin must come from a unit " + session->model->manifest().skeleton + " motion");
    require_range(motion_frame, 0, m.frames - 1, "motion_frame");
    const auto width = static_cast<std::ptrdiff_t>(m.spec().dir_vec_width());
    const auto first = m.dirs.begin() + motion_frame * width;
    store_pin(session, frame, std::vector<float>(first, first + width));
  });
}

C2G2_API c2g2_status c2g2_session_remove_pin(c2g2_session* session, int64_t frame) {
  return guarded("c2g2_session_remove_pin", [&] {
    require_handle(session, "session");
    auto& pins = session->options.pins;
    auto at = std::find_if(pins.begin(), pins.end(), [frame](const KeyframePin& pin) { return pin.frame == frame; });
    if (at == pins.end()) fail(ErrorCode::kInvalidArgument, "frame " + std::to_string(frame) + " has no pin");
    pins.erase(at);
  });
}

C2G2_API c2g2_status c2g2_session_clear_pins(c2g2_session* session) {
  return guarded("c2g2_session_clear_pins", [&] {
    require_handle(session, "session");
    session->options.pins.clear();
  });
}

C2G2_API c2g2_status c2g2_session_pin_frames(const c2g2_session* session, int64_t* dst, size_t capacity,
                                             size_t* written) {
  return guarded("c2g2_session_pin_frames", [&] {
    require_handle(session, "session");
    std::vector<int64_t> frames;
    for (const KeyframePin& pin : session->options.pins) frames.push_back(pin.frame);
    copy_out(frames, dst, capacity, written, "the pin frames");
  });
}

C2G2_API c2g2_status c2g2_session_set_pin_radius(c2g2_session* session, int64_t frames) {
  return guarded("c2g2_session_set_pin_radius", [&] {
    require_handle(session, "session");
    require_range(frames, 1, kMaxPinRadius, "frames");
    session->options.pin_radius = frames;
  });
}

}  // extern "C"
