// c2g2_session_*: generation options, the speech, progress and cancellation,
// and the two runs (a whole take; an interval of a kept take).
#include <cmath>
#include <memory>
#include <string>

#include "audio/audio_report.h"
#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_log.h"
#include "capi/capi_threads.h"
#include "engine/gesture_engine.h"
#include "motion/speaker_profile.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

void set_speech(c2g2_session* session, SpeechAudio speech) {
  for (const std::string& warning : audio_warnings(speech.report)) log_message(C2G2_LOG_WARNING, warning);
  session->speech = std::move(speech.waveform);
}

const Waveform& speech_of(const c2g2_session* session) {
  if (!session->speech)
    fail(ErrorCode::kInvalidArgument, "the session has no speech: call c2g2_session_set_speech_file, "
                                      "c2g2_session_set_speech_encoded or c2g2_session_set_speech_samples first");
  return *session->speech;
}

// The reference after the checks the speaker decoder needs.
std::vector<float> checked_reference(const c2g2_session* session, SpeakerProfile profile) {
  const GestureModel& model = *session->model;
  if (profile.skeleton != model.skeleton())
    fail(ErrorCode::kInvalidArgument, profile.name + ": skeleton " + skeleton_spec(profile.skeleton).name +
                                          " does not match the model's " + model.manifest().skeleton);
  if (!model.has_speaker_decoder())
    fail(ErrorCode::kModelIncompatible, "model pack '" + model.manifest().name +
                                            "' has no speaker-related decoder, so it cannot make real-length output");
  profile.validate(profile.name);
  return profile.bone_vectors;
}

// The session's options for one run, with the progress hook that calls the
// user's callback and honours c2g2_session_cancel.
GenerationOptions run_options(c2g2_session* session) {
  GenerationOptions options = session->options;
  options.threads = session->threads >= 0 ? session->threads : process_compute_threads();
  options.progress = [session](int64_t done, int64_t total) {
    if (session->progress && session->progress(done, total, session->progress_user_data) != 0) return false;
    return !session->cancel_requested.exchange(false);
  };
  return options;
}

void store_result(GenerationResult result, c2g2_motion** out_unit, c2g2_motion** out_real) {
  std::unique_ptr<c2g2_motion> unit(new_motion_handle(std::move(result.unit)));
  std::unique_ptr<c2g2_motion> real(result.real && out_real ? new_motion_handle(std::move(*result.real)) : nullptr);
  *out_unit = unit.release();
  if (out_real) *out_real = real.release();
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_session_create(const c2g2_model* model, c2g2_session** out_session) {
  return guarded("c2g2_session_create", [&] {
    require_handle(model, "model");
    require(out_session, "out_session");
    auto* session = new c2g2_session;
    session->model = model->model;
    *out_session = session;
  });
}

C2G2_API void c2g2_session_destroy(c2g2_session* session) { destroy_handle(session); }

C2G2_API c2g2_status c2g2_session_set_sampler(c2g2_session* session, int32_t sampler) {
  return guarded("c2g2_session_set_sampler", [&] {
    require_handle(session, "session");
    require_range(sampler, C2G2_SAMPLER_DDPM, C2G2_SAMPLER_DDIM, "sampler (C2G2_SAMPLER_DDPM or C2G2_SAMPLER_DDIM)");
    session->options.sampler = sampler == C2G2_SAMPLER_DDIM ? SamplerKind::kDdim : SamplerKind::kDdpm;
  });
}

C2G2_API c2g2_status c2g2_session_set_steps(c2g2_session* session, int64_t steps) {
  return guarded("c2g2_session_set_steps", [&] {
    require_handle(session, "session");
    require_range(steps, 0, 100000, "steps");
    session->options.steps = steps;
  });
}

C2G2_API c2g2_status c2g2_session_set_ddim_eta(c2g2_session* session, double eta) {
  return guarded("c2g2_session_set_ddim_eta", [&] {
    require_handle(session, "session");
    if (!(eta >= 0.0 && eta <= 1.0)) fail(ErrorCode::kInvalidArgument, "eta must be in [0, 1], got " + std::to_string(eta));
    session->options.ddim_eta = eta;
  });
}

C2G2_API c2g2_status c2g2_session_set_guidance_scale(c2g2_session* session, double scale) {
  return guarded("c2g2_session_set_guidance_scale", [&] {
    require_handle(session, "session");
    if (std::isnan(scale) || scale > kMaxGuidanceScale)
      fail(ErrorCode::kInvalidArgument, "guidance scale must be in [0, " + std::to_string(kMaxGuidanceScale) +
                                            "] (negative: the model's own), got " + std::to_string(scale));
    if (scale < 0.0) session->options.guidance_scale.reset();
    else session->options.guidance_scale = scale;
  });
}

C2G2_API c2g2_status c2g2_session_set_seed(c2g2_session* session, uint64_t seed) {
  return guarded("c2g2_session_set_seed", [&] {
    require_handle(session, "session");
    session->options.seed = seed;
  });
}

C2G2_API c2g2_status c2g2_session_set_as_run(c2g2_session* session, int32_t as_run) {
  return guarded("c2g2_session_set_as_run", [&] {
    require_handle(session, "session");
    session->options.as_run = as_run != 0;
  });
}

C2G2_API c2g2_status c2g2_session_set_threads(c2g2_session* session, int32_t threads) {
  return guarded("c2g2_session_set_threads", [&] {
    require_handle(session, "session");
    require_range(threads, -1, 1024, "threads");
    session->threads = threads;
  });
}

C2G2_API c2g2_status c2g2_session_set_fast_kernels(c2g2_session* session, int32_t enabled) {
  return guarded("c2g2_session_set_fast_kernels", [&] {
    require_handle(session, "session");
    session->options.fast_kernels = enabled != 0;
  });
}

C2G2_API c2g2_status c2g2_session_set_seed_poses(c2g2_session* session, const float* dirs, size_t count) {
  return guarded("c2g2_session_set_seed_poses", [&] {
    require_handle(session, "session");
    const ModelPackManifest& m = session->model->manifest();
    const size_t expected = static_cast<size_t>(m.n_pre_poses * m.pose_dim);
    if (count != 0 && count != expected)
      fail(ErrorCode::kInvalidArgument, "seed poses must be " + std::to_string(m.n_pre_poses) + " frames × " +
                                            std::to_string(m.pose_dim) + " = " + std::to_string(expected) +
                                            " floats (or 0 for the mean pose), got " + std::to_string(count));
    std::vector<float> poses;
    if (count) poses.assign(require(dirs, "dirs"), dirs + count);
    for (float v : poses)
      if (!std::isfinite(v)) fail(ErrorCode::kInvalidArgument, "seed poses contain NaN or Inf");
    session->options.seed_poses = std::move(poses);
  });
}

C2G2_API c2g2_status c2g2_session_set_seed_poses_from_motion(c2g2_session* session, const c2g2_motion* motion) {
  return guarded("c2g2_session_set_seed_poses_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    const Motion& m = motion->motion;
    const ModelPackManifest& manifest = session->model->manifest();
    if (m.representation != DirRepresentation::kUnit || m.skeleton != session->model->skeleton() ||
        m.frames < manifest.n_pre_poses)
      fail(ErrorCode::kInvalidArgument, "seed poses must come from a unit " + manifest.skeleton + " motion of at least " +
                                            std::to_string(manifest.n_pre_poses) + " frames");
    session->options.seed_poses.assign(m.dirs.begin(),
                                       m.dirs.begin() + static_cast<std::ptrdiff_t>(manifest.n_pre_poses * manifest.pose_dim));
  });
}

C2G2_API c2g2_status c2g2_session_set_reference(c2g2_session* session, const float* bone_vectors, size_t count) {
  return guarded("c2g2_session_set_reference", [&] {
    require_handle(session, "session");
    if (count == 0) {
      session->options.reference_frame.clear();
      return;
    }
    const size_t expected = static_cast<size_t>(session->model->manifest().pose_dim);
    if (count != expected)
      fail(ErrorCode::kInvalidArgument, "the reference must be " + std::to_string(expected) +
                                            " floats (one frame of real-length bone vectors), got " + std::to_string(count));
    SpeakerProfile profile;
    profile.name = "reference";
    profile.skeleton = session->model->skeleton();
    profile.bone_vectors.assign(require(bone_vectors, "bone_vectors"), bone_vectors + count);
    session->options.reference_frame = checked_reference(session, std::move(profile));
  });
}

C2G2_API c2g2_status c2g2_session_set_reference_from_motion(c2g2_session* session, const c2g2_motion* motion,
                                                            int64_t frame) {
  return guarded("c2g2_session_set_reference_from_motion", [&] {
    require_handle(session, "session");
    require_handle(motion, "motion");
    session->options.reference_frame =
        checked_reference(session, speaker_from_motion(motion->motion, frame, "reference motion"));
  });
}

C2G2_API c2g2_status c2g2_session_set_reference_file(c2g2_session* session, const char* path, int64_t frame) {
  return guarded("c2g2_session_set_reference_file", [&] {
    require_handle(session, "session");
    require(path, "path");
    SpeakerProfile profile = read_speaker_reference(path, frame);
    profile.name = path;
    session->options.reference_frame = checked_reference(session, std::move(profile));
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
    *out_samples = speech_of(session).size();
  });
}

C2G2_API c2g2_status c2g2_session_copy_speech(const c2g2_session* session, float* dst, size_t capacity,
                                              size_t* written) {
  return guarded("c2g2_session_copy_speech", [&] {
    require_handle(session, "session");
    copy_out(speech_of(session).samples, dst, capacity, written, "the speech samples");
  });
}

C2G2_API c2g2_status c2g2_session_take_frame_count(const c2g2_session* session, int64_t* out_frames) {
  return guarded("c2g2_session_take_frame_count", [&] {
    require_handle(session, "session");
    require(out_frames, "out_frames");
    *out_frames = take_frame_count(window_count(speech_of(session).size()));
  });
}

C2G2_API c2g2_status c2g2_session_generate(c2g2_session* session, c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_generate", [&] {
    require_handle(session, "session");
    require(out_unit, "out_unit");
    store_result(generate(*session->model, speech_of(session), run_options(session)), out_unit, out_real);
  });
}

C2G2_API c2g2_status c2g2_session_inbetween(c2g2_session* session, const c2g2_motion* keep, int64_t begin,
                                            int64_t end, c2g2_motion** out_unit, c2g2_motion** out_real) {
  return guarded("c2g2_session_inbetween", [&] {
    require_handle(session, "session");
    require_handle(keep, "keep");
    require(out_unit, "out_unit");
    store_result(inbetween(*session->model, speech_of(session), keep->motion, begin, end, run_options(session)),
                 out_unit, out_real);
  });
}

C2G2_API c2g2_status c2g2_session_cancel(c2g2_session* session) {
  return guarded("c2g2_session_cancel", [&] {
    require_handle(session, "session");
    session->cancel_requested.store(true);
  });
}

}  // extern "C"
