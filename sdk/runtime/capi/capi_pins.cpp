// c2g2_session_*pin*: keyframe pins, kept by the session in frame order and
// handed to every run (GestureSession checks them; sampler/keyframe_pins.h
// does the pinning).
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"

using namespace c2g2;
using namespace c2g2::capi;

extern "C" {

C2G2_API c2g2_status c2g2_session_set_pin(c2g2_session* session, int64_t frame, const float* dirs, size_t count) {
  return guarded("c2g2_session_set_pin", [&] {
    require_handle(session, "session");
    require(dirs, "dirs");
    session->session.set_pin(frame, std::vector<float>(dirs, dirs + count));
  });
}

C2G2_API c2g2_status c2g2_session_set_pin_from_motion(c2g2_session* session, int64_t frame, const c2g2_motion* motion,
                                                      int64_t motion_frame) {
  return guarded("c2g2_session_set_pin_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    session->session.set_pin_from_motion(frame, motion->motion, motion_frame);
  });
}

C2G2_API c2g2_status c2g2_session_remove_pin(c2g2_session* session, int64_t frame) {
  return guarded("c2g2_session_remove_pin", [&] {
    require_handle(session, "session");
    session->session.remove_pin(frame);
  });
}

C2G2_API c2g2_status c2g2_session_clear_pins(c2g2_session* session) {
  return guarded("c2g2_session_clear_pins", [&] {
    require_handle(session, "session");
    session->session.clear_pins();
  });
}

C2G2_API c2g2_status c2g2_session_pin_frames(const c2g2_session* session, int64_t* dst, size_t capacity,
                                             size_t* written) {
  return guarded("c2g2_session_pin_frames", [&] {
    require_handle(session, "session");
    copy_out(session->session.pin_frames(), dst, capacity, written, "the pin frames");
  });
}

C2G2_API c2g2_status c2g2_session_set_pin_radius(c2g2_session* session, int64_t frames) {
  return guarded("c2g2_session_set_pin_radius", [&] {
    require_handle(session, "session");
    session->session.set_pin_radius(frames);
  });
}

}  // extern "C"
