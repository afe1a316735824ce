// c2g2_session_*: generation options, the speech, progress and cancellation,
// and the runs (a whole take; an interval of a kept take). Each call is a
// shim over GestureSession (engine/gesture_session.h), which owns the checks.
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "audio/audio_report.h"
#include "audio/speech_audio.h"
#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_isa.h"
#include "capi/capi_log.h"
#include "capi/capi_reference.h"
#include "capi/capi_structs.h"
#include "motion/speaker_profile.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

void set_speech(c2g2_session* session, SpeechAudio speech) {
  for (const std::string& warning : audio_warnings(speech.report)) log_message(C2G2_LOG_WARNING, warning);
  session->session.set_speech(std::move(speech.waveform));
}

// Refuses a session without speech, saying how to give it.
void require_speech(const c2g2_session* session) {
  if (!session->session.has_speech())
    fail(ErrorCode::kInvalidArgument, "the session has no speech: call c2g2_session_set_speech_file, "
                                      "c2g2_session_set_speech_encoded or c2g2_session_set_speech_samples first");
}

std::optional<SamplerKind> sampler_from(int32_t sampler) {
  require_range(sampler, C2G2_SAMPLER_DEFAULT, C2G2_SAMPLER_DDIM,
                "sampler (C2G2_SAMPLER_DDPM, C2G2_SAMPLER_DDIM or C2G2_SAMPLER_DEFAULT)");
  if (sampler == C2G2_SAMPLER_DEFAULT) return std::nullopt;
  return sampler == C2G2_SAMPLER_DDIM ? SamplerKind::kDdim : SamplerKind::kDdpm;
}

std::optional<uint64_t> seed_from(uint64_t seed) {
  if (seed == C2G2_SEED_DEFAULT) return std::nullopt;
  return seed;
}

c2g2_run_options default_run_options() {
  c2g2_run_options o;
  c2g2_run_options_init(&o);
  return o;
}

// A caller's c2g2_run_options (of any size this library takes) as settings.
RunSettings run_settings_from(const c2g2_run_options& given) {
  const c2g2_run_options o = read_struct(given, default_run_options(), C2G2_STRUCT_RUN_OPTIONS, "options");
  RunSettings s;
  s.sampler = sampler_from(o.sampler);
  s.threads = o.threads;
  s.steps = o.steps;
  s.ddim_eta = unless_negative(o.ddim_eta, "options->ddim_eta");
  s.guidance_scale = unless_negative(o.guidance_scale, "options->guidance_scale");
  s.seed = seed_from(o.seed);
  s.as_run = o.as_run != 0;
  s.fast_kernels = o.fast_kernels != 0;
  s.isa = isa_from(o.isa, "options->isa");
  s.precision = precision_from(o.precision, "options->precision");
  s.device = device_from(o.device, "options->device");
  s.pin_radius = o.pin_radius == 0 ? kDefaultPinRadius : o.pin_radius;
  return s;
}

// The user's progress callback, which may cancel the run.
RunProgress progress_of(const c2g2_session* session) {
  if (!session->progress) return {};
  return [session](int64_t done, int64_t total) {
    return session->progress(done, total, session->progress_user_data) == 0;
  };
}

void store_result(GenerationResult result, c2g2_motion** out_unit, c2g2_motion** out_real) {
  std::unique_ptr<c2g2_motion> unit(new_motion_handle(std::move(result.unit)));
  std::unique_ptr<c2g2_motion> real(result.real && out_real ? new_motion_handle(std::move(*result.real)) : nullptr);
  *out_unit = unit.release();
  if (out_real) *out_real = real.release();
}

void generate_into(c2g2_session* session, const c2g2_run_options* options, c2g2_motion** out_unit,
                   c2g2_motion** out_real) {
  require_handle(session, "session");
  require(out_unit, "out_unit");
  const std::optional<RunSettings> settings = options ? std::optional(run_settings_from(*options)) : std::nullopt;
  require_speech(session);
  store_result(session->session.generate(settings ? &*settings : nullptr, progress_of(session)), out_unit, out_real);
}

void inbetween_into(c2g2_session* session, const c2g2_run_options* options, const c2g2_motion* keep, int64_t begin,
                    int64_t end, c2g2_motion** out_unit, c2g2_motion** out_real) {
  require_handle(session, "session");
  require_handle(keep, "keep");
  require(out_unit, "out_unit");
  const std::optional<RunSettings> settings = options ? std::optional(run_settings_from(*options)) : std::nullopt;
  require_speech(session);
  store_result(session->session.inbetween(keep->motion, begin, end, settings ? &*settings : nullptr,
                                          progress_of(session)),
               out_unit, out_real);
}

}  // namespace

extern "C" {

C2G2_API void c2g2_run_options_init(c2g2_run_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
  options->sampler = C2G2_SAMPLER_DEFAULT;
  options->threads = -1;
  options->ddim_eta = -1.0;
  options->guidance_scale = -1.0;
  options->seed = C2G2_SEED_DEFAULT;
  options->fast_kernels = 1;
}

C2G2_API c2g2_status c2g2_session_create(const c2g2_model* model, c2g2_session** out_session) {
  return guarded("c2g2_session_create", [&] {
    require_handle(model, "model");
    require(out_session, "out_session");
    *out_session = new c2g2_session(model->model);
  });
}

C2G2_API void c2g2_session_destroy(c2g2_session* session) { destroy_handle(session); }

C2G2_API c2g2_status c2g2_session_set_sampler(c2g2_session* session, int32_t sampler) {
  return guarded("c2g2_session_set_sampler", [&] {
    require_handle(session, "session");
    session->session.set_sampler(sampler_from(sampler));
  });
}

C2G2_API c2g2_status c2g2_session_set_steps(c2g2_session* session, int64_t steps) {
  return guarded("c2g2_session_set_steps", [&] {
    require_handle(session, "session");
    session->session.set_steps(steps);
  });
}

C2G2_API c2g2_status c2g2_session_set_ddim_eta(c2g2_session* session, double eta) {
  return guarded("c2g2_session_set_ddim_eta", [&] {
    require_handle(session, "session");
    session->session.set_ddim_eta(unless_negative(eta, "eta"));
  });
}

C2G2_API c2g2_status c2g2_session_set_guidance_scale(c2g2_session* session, double scale) {
  return guarded("c2g2_session_set_guidance_scale", [&] {
    require_handle(session, "session");
    session->session.set_guidance_scale(unless_negative(scale, "guidance scale"));
  });
}

C2G2_API c2g2_status c2g2_session_set_seed(c2g2_session* session, uint64_t seed) {
  return guarded("c2g2_session_set_seed", [&] {
    require_handle(session, "session");
    session->session.set_seed(seed_from(seed));
  });
}

C2G2_API c2g2_status c2g2_session_set_as_run(c2g2_session* session, int32_t as_run) {
  return guarded("c2g2_session_set_as_run", [&] {
    require_handle(session, "session");
    session->session.set_as_run(as_run != 0);
  });
}

C2G2_API c2g2_status c2g2_session_set_threads(c2g2_session* session, int32_t threads) {
  return guarded("c2g2_session_set_threads", [&] {
    require_handle(session, "session");
    session->session.set_threads(threads);
  });
}

C2G2_API c2g2_status c2g2_session_set_fast_kernels(c2g2_session* session, int32_t enabled) {
  return guarded("c2g2_session_set_fast_kernels", [&] {
    require_handle(session, "session");
    session->session.set_fast_kernels(enabled != 0);
  });
}

C2G2_API c2g2_status c2g2_session_set_isa(c2g2_session* session, int32_t isa) {
  return guarded("c2g2_session_set_isa", [&] {
    require_handle(session, "session")->session.set_isa(isa_from(isa, "isa"));
  });
}

C2G2_API c2g2_status c2g2_session_set_precision(c2g2_session* session, int32_t precision) {
  return guarded("c2g2_session_set_precision", [&] {
    require_handle(session, "session")->session.set_precision(precision_from(precision, "precision"));
  });
}

C2G2_API c2g2_status c2g2_session_set_device(c2g2_session* session, int32_t device) {
  return guarded("c2g2_session_set_device", [&] {
    require_handle(session, "session")->session.set_device(device_from(device, "device"));
  });
}

C2G2_API c2g2_status c2g2_session_set_seed_poses(c2g2_session* session, const float* dirs, size_t count) {
  return guarded("c2g2_session_set_seed_poses", [&] {
    require_handle(session, "session");
    std::vector<float> poses;
    if (count) poses.assign(require(dirs, "dirs"), dirs + count);
    session->session.set_seed_poses(std::move(poses));
  });
}

C2G2_API c2g2_status c2g2_session_set_seed_poses_from_motion(c2g2_session* session, const c2g2_motion* motion) {
  return guarded("c2g2_session_set_seed_poses_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    session->session.set_seed_poses_from_motion(motion->motion);
  });
}

C2G2_API c2g2_status c2g2_session_set_reference(c2g2_session* session, const float* bone_vectors, size_t count) {
  return guarded("c2g2_session_set_reference", [&] {
    require_handle(session, "session");
    if (count == 0) {
      session->session.clear_reference();
      return;
    }
    session->session.set_reference(reference_from_floats(session->session.model(), bone_vectors, count));
  });
}

C2G2_API c2g2_status c2g2_session_set_reference_from_motion(c2g2_session* session, const c2g2_motion* motion,
                                                            int64_t frame) {
  return guarded("c2g2_session_set_reference_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    session->session.set_reference(speaker_from_motion(motion->motion, frame, "reference motion"));
  });
}

C2G2_API c2g2_status c2g2_session_set_reference_file(c2g2_session* session, const char* path, int64_t frame) {
  return guarded("c2g2_session_set_reference_file", [&] {
    require_handle(session, "session");
    session->session.set_reference(reference_from_file(path, frame));
  });
}

C2G2_API c2g2_status c2g2_session_set_progress_callback(c2g2_session* session, c2g2_progress_fn callback,
                                                        void* user_data) {
  return guarded("c2g2_session_set_progress_callback", [&] {
    require_handle(session, "session");
    session->progress = callback;
    session->progress_user_data = callback ? user_data : nullptr;
  });
}

C2G2_API c2g2_status c2g2_session_set_speech_file(c2g2_session* session, const char* path) {
  return guarded("c2g2_session_set_speech_file", [&] {
    require_handle(session, "session");
    set_speech(session, load_speech(require(path, "path")));
  });
}

C2G2_API c2g2_status c2g2_session_set_speech_encoded(c2g2_session* session, const void* data, size_t size) {
  return guarded("c2g2_session_set_speech_encoded", [&] {
    require_handle(session, "session");
    set_speech(session, load_speech_from_memory(require(data, "data"), size, "speech buffer"));
  });
}

C2G2_API c2g2_status c2g2_session_set_speech_samples(c2g2_session* session, const float* interleaved, int64_t frames,
                                                     int32_t channels, int32_t sample_rate) {
  return guarded("c2g2_session_set_speech_samples", [&] {
    require_handle(session, "session");
    require(interleaved, "interleaved");
    require_range(channels, 1, kMaxInputChannels, "channels");
    require_range(sample_rate, kMinInputSampleRate, kMaxInputSampleRate, "sample_rate");
    set_speech(session, convert_to_speech(interleaved, frames, channels, sample_rate, "speech samples"));
  });
}

C2G2_API c2g2_status c2g2_session_speech_sample_count(const c2g2_session* session, int64_t* out_samples) {
  return guarded("c2g2_session_speech_sample_count", [&] {
    require_handle(session, "session");
    require(out_samples, "out_samples");
    require_speech(session);
    *out_samples = session->session.speech().size();
  });
}

C2G2_API c2g2_status c2g2_session_copy_speech(const c2g2_session* session, float* dst, size_t capacity,
                                              size_t* written) {
  return guarded("c2g2_session_copy_speech", [&] {
    require_handle(session, "session");
    require_speech(session);
    copy_out(session->session.speech().samples, dst, capacity, written, "the speech samples");
  });
}

C2G2_API c2g2_status c2g2_session_take_frame_count(const c2g2_session* session, int64_t* out_frames) {
  return guarded("c2g2_session_take_frame_count", [&] {
    require_handle(session, "session");
    require(out_frames, "out_frames");
    require_speech(session);
    *out_frames = session->session.take_frame_count();
  });
}

C2G2_API c2g2_status c2g2_session_generate(c2g2_session* session, c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_generate", [&] { generate_into(session, nullptr, out_unit, out_real); });
}

C2G2_API c2g2_status c2g2_session_inbetween(c2g2_session* session, const c2g2_motion* keep, int64_t begin,
                                            int64_t end, c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_inbetween",
                 [&] { inbetween_into(session, nullptr, keep, begin, end, out_unit, out_real); });
}

C2G2_API c2g2_status c2g2_session_generate_with_options(c2g2_session* session, const c2g2_run_options* options,
                                                        c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_generate_with_options",
                 [&] { generate_into(session, options, out_unit, out_real); });
}

C2G2_API c2g2_status c2g2_session_inbetween_with_options(c2g2_session* session, const c2g2_run_options* options,
                                                         const c2g2_motion* keep, int64_t begin, int64_t end,
                                                         c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_inbetween_with_options",
                 [&] { inbetween_into(session, options, keep, begin, end, out_unit, out_real); });
}

C2G2_API c2g2_status c2g2_session_cancel(c2g2_session* session) {
  return guarded("c2g2_session_cancel", [&] {
    require_handle(session, "session");
    session->session.cancel();
  });
}

}  // extern "C"
