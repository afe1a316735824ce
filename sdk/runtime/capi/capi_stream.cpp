// c2g2_stream_*: live streams. Each call is a shim over GestureStream
// (stream/gesture_stream.h); the options are checked once, by the plan.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_isa.h"
#include "capi/capi_reference.h"
#include "capi/capi_structs.h"
#include "core/limits.h"
#include "core/limits.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

c2g2_stream_options default_stream_options() {
  c2g2_stream_options o;
  c2g2_stream_options_init(&o);
  return o;
}

// A caller's options (of any size this library takes, or NULL), with the defaults for what it lacks.
c2g2_stream_options read_stream_options(const c2g2_stream_options* given) {
  return given ? read_struct(*given, default_stream_options(), C2G2_STRUCT_STREAM_OPTIONS, "options")
               : default_stream_options();
}

StreamOptions stream_options_from(const c2g2_stream_options& o) {
  StreamOptions s;
  s.lookahead_seconds = unless_negative(o.lookahead_seconds, "options->lookahead_seconds").value_or(kDefaultStreamLookaheadSeconds);
  s.hop_frames = o.hop_frames;
  s.threads = o.threads;
  s.steps = o.steps;
  s.ddim_eta = unless_negative(o.ddim_eta, "options->ddim_eta");
  s.guidance_scale = unless_negative(o.guidance_scale, "options->guidance_scale");
  if (o.seed != C2G2_SEED_DEFAULT) s.seed = o.seed;
  s.fast_kernels = o.fast_kernels != 0;
  s.isa = isa_from(o.isa, "options->isa");
  s.precision = precision_from(o.precision, "options->precision");
  s.device = device_from(o.device, "options->device");
  s.history_seconds = o.history_seconds == 0.0 ? kDefaultStreamHistorySeconds : o.history_seconds;
  s.keyframe_radius = o.keyframe_radius == 0 ? kDefaultPinRadius : o.keyframe_radius;
  return s;
}

// A pose into the caller's buffer; with dst NULL only its size, whether or
// not the pose is ready.
template <class Read>
void read_pose(const c2g2_stream* stream, float* dst, size_t capacity, size_t* written, Read&& read) {
  const GestureStream& s = require_handle(stream, "stream")->stream;
  std::vector<float> pose(size_t(s.pose_dim()));
  if (dst) read(s, pose.data());
  copy_out(pose, dst, capacity, written, "the pose");
}

// The frame of the speech's clock nearest `seconds`.
int64_t keyframe_frame(const GestureStream& stream, double seconds) {
  if (!std::isfinite(seconds) || seconds < 0 || seconds > kMaxStreamHistorySeconds)
    fail(ErrorCode::kInvalidArgument, "the keyframe's time " + std::to_string(seconds) + " s is not a time of the stream");
  return std::llround(seconds * stream.model().manifest().fps);
}

}  // namespace

C2G2_API void c2g2_stream_options_init(c2g2_stream_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
  options->lookahead_seconds = -1.0;
  options->threads = 1;
  options->ddim_eta = -1.0;
  options->guidance_scale = -1.0;
  options->seed = C2G2_SEED_DEFAULT;
  options->fast_kernels = 1;
}

C2G2_API c2g2_status c2g2_stream_create(const c2g2_model* model, const c2g2_stream_options* options,
                                        c2g2_stream** out_stream) {
  return guarded("c2g2_stream_create", [&] {
    require_handle(model, "model");
    require(out_stream, "out_stream");
    const c2g2_stream_options o = read_stream_options(options);
    auto stream = std::make_unique<c2g2_stream>(model->model, stream_options_from(o));
    if (o.worker_thread) stream->stream.start_worker();
    *out_stream = stream.release();
  });
}

C2G2_API void c2g2_stream_destroy(c2g2_stream* stream) { destroy_handle(stream); }

C2G2_API c2g2_status c2g2_stream_push_float(c2g2_stream* stream, const float* interleaved, int64_t frames,
                                            int32_t channels, int32_t sample_rate) {
  return guarded("c2g2_stream_push_float", [&] {
    require_handle(stream, "stream")->stream.push(interleaved, frames, sample_rate, channels);
  });
}

C2G2_API c2g2_status c2g2_stream_push_int16(c2g2_stream* stream, const int16_t* interleaved, int64_t frames,
                                            int32_t channels, int32_t sample_rate) {
  return guarded("c2g2_stream_push_int16", [&] {
    require_handle(stream, "stream")->stream.push(interleaved, frames, sample_rate, channels);
  });
}

C2G2_API c2g2_status c2g2_stream_end_speech(c2g2_stream* stream) {
  return guarded("c2g2_stream_end_speech", [&] { require_handle(stream, "stream")->stream.end_speech(); });
}

C2G2_API c2g2_status c2g2_stream_reset(c2g2_stream* stream) {
  return guarded("c2g2_stream_reset", [&] { require_handle(stream, "stream")->stream.reset(); });
}

C2G2_API c2g2_status c2g2_stream_insert_keyframe(c2g2_stream* stream, double seconds, const float* dirs,
                                                 size_t count) {
  return guarded("c2g2_stream_insert_keyframe", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    require(dirs, "dirs");
    s.insert_keyframe(keyframe_frame(s, seconds), std::vector<float>(dirs, dirs + count));
  });
}

C2G2_API c2g2_status c2g2_stream_insert_keyframe_from_motion(c2g2_stream* stream, double seconds,
                                                             const c2g2_motion* motion, int64_t motion_frame) {
  return guarded("c2g2_stream_insert_keyframe_from_motion", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    const Motion& m = require_handle(motion, "motion")->motion;
    if (m.skeleton != s.model().skeleton() || m.representation != DirRepresentation::kUnit)
      fail(ErrorCode::kInvalidArgument, "the keyframe's motion must be a unit motion of the model's skeleton (" +
                                            s.model().manifest().skeleton + ")");
    require_range(motion_frame, 0, m.frames - 1, "motion_frame");
    const size_t width = size_t(s.pose_dim());
    s.insert_keyframe(keyframe_frame(s, seconds),
                      std::vector<float>(m.dirs.begin() + motion_frame * int64_t(width),
                                         m.dirs.begin() + (motion_frame + 1) * int64_t(width)));
  });
}

C2G2_API c2g2_status c2g2_stream_start_from(c2g2_stream* stream, const float* dirs, size_t count) {
  return guarded("c2g2_stream_start_from", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    require(dirs, "dirs");
    if (count > size_t(kMaxStreamStartFrames * s.pose_dim()))
      fail(ErrorCode::kInvalidArgument, "count " + std::to_string(count) + " is more than " +
                                            std::to_string(kMaxStreamStartFrames) + " poses of " +
                                            std::to_string(s.pose_dim()) + " floats");
    s.start_from(std::vector<float>(dirs, dirs + count));
  });
}

C2G2_API c2g2_status c2g2_stream_process(c2g2_stream* stream, int64_t* out_frames_ready) {
  return guarded("c2g2_stream_process", [&] {
    const int64_t ready = require_handle(stream, "stream")->stream.process();
    if (out_frames_ready) *out_frames_ready = ready;
  });
}

C2G2_API c2g2_status c2g2_streams_process(c2g2_stream* const* streams, size_t count, int64_t* out_hops) {
  return guarded("c2g2_streams_process", [&] {
    if (!streams && count > 0) fail(ErrorCode::kInvalidArgument, "streams is NULL");
    if (count > kMaxStreamsProcessedTogether)
      fail(ErrorCode::kInvalidArgument, std::to_string(count) + " streams: at most " +
                                            std::to_string(kMaxStreamsProcessedTogether) + " are processed together");
    std::vector<GestureStream*> list;
    for (size_t i = 0; i < count; ++i) list.push_back(&require_handle(streams[i], "stream")->stream);
    const int64_t hops = GestureStream::process_together(list);
    if (out_hops) *out_hops = hops;
  });
}

C2G2_API c2g2_status c2g2_stream_set_ready_callback(c2g2_stream* stream, c2g2_stream_ready_fn callback,
                                                    void* user_data) {
  return guarded("c2g2_stream_set_ready_callback", [&] {
    require_handle(stream, "stream");
    if (!callback) return stream->stream.set_ready_callback(nullptr);
    stream->stream.set_ready_callback([callback, user_data](int64_t frames) { callback(frames, user_data); });
  });
}

C2G2_API c2g2_status c2g2_stream_frames_ready(const c2g2_stream* stream, int64_t* out_frames) {
  return get_property("c2g2_stream_frames_ready", stream, "stream", out_frames,
                      [](const c2g2_stream& s) { return s.stream.frames_ready(); });
}

C2G2_API c2g2_status c2g2_stream_finished(const c2g2_stream* stream, int32_t* out_finished) {
  return get_property("c2g2_stream_finished", stream, "stream", out_finished,
                      [](const c2g2_stream& s) { return int32_t(s.stream.finished() ? 1 : 0); });
}

C2G2_API c2g2_status c2g2_stream_latency_seconds(const c2g2_stream* stream, double* out_seconds) {
  return get_property("c2g2_stream_latency_seconds", stream, "stream", out_seconds, [](const c2g2_stream& s) {
    return s.stream.plan().latency_seconds();
  });
}

C2G2_API c2g2_status c2g2_stream_playback_delay_seconds(const c2g2_stream* stream, double* out_seconds) {
  return get_property("c2g2_stream_playback_delay_seconds", stream, "stream", out_seconds,
                      [](const c2g2_stream& s) { return s.stream.playback_delay_seconds(); });
}

C2G2_API c2g2_status c2g2_stream_read_frame(const c2g2_stream* stream, int64_t frame, float* dst, size_t capacity,
                                            size_t* written) {
  return guarded("c2g2_stream_read_frame", [&] {
    read_pose(stream, dst, capacity, written, [&](const GestureStream& s, float* pose) { s.read_frame(frame, pose); });
  });
}

C2G2_API c2g2_status c2g2_stream_read_time(const c2g2_stream* stream, double seconds, float* dst, size_t capacity,
                                           size_t* written) {
  return guarded("c2g2_stream_read_time", [&] {
    read_pose(stream, dst, capacity, written, [&](const GestureStream& s, float* pose) { s.read_time(seconds, pose); });
  });
}

C2G2_API c2g2_status c2g2_stream_set_reference(c2g2_stream* stream, const float* bone_vectors, size_t count) {
  return guarded("c2g2_stream_set_reference", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    if (count == 0) return s.clear_reference();
    s.set_reference(reference_from_floats(s.model(), bone_vectors, count));
  });
}

C2G2_API c2g2_status c2g2_stream_set_reference_from_motion(c2g2_stream* stream, const c2g2_motion* motion,
                                                           int64_t frame) {
  return guarded("c2g2_stream_set_reference_from_motion", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    s.set_reference(speaker_from_motion(require_handle(motion, "motion")->motion, frame, "reference motion"));
  });
}

C2G2_API c2g2_status c2g2_stream_set_reference_file(c2g2_stream* stream, const char* path, int64_t frame) {
  return guarded("c2g2_stream_set_reference_file", [&] {
    require_handle(stream, "stream")->stream.set_reference(reference_from_file(path, frame));
  });
}

C2G2_API c2g2_status c2g2_stream_read_frame_real(const c2g2_stream* stream, int64_t frame, float* dst,
                                                 size_t capacity, size_t* written) {
  return guarded("c2g2_stream_read_frame_real", [&] {
    read_pose(stream, dst, capacity, written,
              [&](const GestureStream& s, float* pose) { s.read_frame_real(frame, pose); });
  });
}

C2G2_API c2g2_status c2g2_stream_read_time_real(const c2g2_stream* stream, double seconds, float* dst,
                                                size_t capacity, size_t* written) {
  return guarded("c2g2_stream_read_time_real", [&] {
    read_pose(stream, dst, capacity, written,
              [&](const GestureStream& s, float* pose) { s.read_time_real(seconds, pose); });
  });
}

C2G2_API c2g2_status c2g2_stream_poll_event(c2g2_stream* stream, int32_t* out_has_event, int32_t* out_kind,
                                            double* out_seconds) {
  return guarded("c2g2_stream_poll_event", [&] {
    GestureStream& s = require_handle(stream, "stream")->stream;
    require(out_has_event, "out_has_event");
    require(out_kind, "out_kind");
    require(out_seconds, "out_seconds");
    const std::optional<StreamEvent> event = s.poll_event();
    *out_has_event = event ? 1 : 0;
    *out_kind = !event ? 0
                : event->kind == StreamEvent::Kind::kStroke ? C2G2_STREAM_EVENT_STROKE
                                                            : C2G2_STREAM_EVENT_SPEECH_ONSET;
    *out_seconds = event ? event->seconds : 0.0;
  });
}
