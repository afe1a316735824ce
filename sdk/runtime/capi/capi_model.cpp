// c2g2_model_*: loading model packs from a directory, from memory and through
// a user reader, and what a host needs to know about a loaded model.
#include <algorithm>
#include <cstring>
#include <string>

#include "c2g2/c2g2.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_structs.h"
#include "core/limits.h"
#include "engine/gesture_engine.h"
#include "io/model_pack_manifest.h"
#include "io/safetensors.h"
#include "sampler/generation_plan.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

// One file of a pack through the user's reader, checked at every step. The
// size the reader announces is checked against the file's limit, and the
// buffer grows with the bytes that actually arrive, so a reader that claims
// gigabytes and delivers nothing costs nothing.
std::string read_through(const c2g2_model_reader& reader, const char* name, uint64_t max_bytes,
                         const std::string& label) {
  constexpr uint64_t kChunkBytes = uint64_t(16) << 20;
  const int64_t size = reader.size(name, reader.user_data);
  if (size < 0) fail(ErrorCode::kIo, label + ": the reader has no " + name);
  if (static_cast<uint64_t>(size) > max_bytes)
    fail(ErrorCode::kInvalidArgument, label + ": the reader announces " + std::to_string(size) + " bytes of " + name +
                                          ", more than the limit of " + std::to_string(max_bytes));
  std::string bytes;
  uint64_t at = 0;
  while (at < static_cast<uint64_t>(size)) {
    const size_t want = static_cast<size_t>(std::min(static_cast<uint64_t>(size) - at, kChunkBytes));
    bytes.resize(static_cast<size_t>(at) + want);
    const int64_t got = reader.read(name, at, &bytes[static_cast<size_t>(at)], want, reader.user_data);
    if (got < 0) fail(ErrorCode::kIo, label + ": the reader failed reading " + name + " at byte " + std::to_string(at));
    if (got == 0 || static_cast<uint64_t>(got) > want)
      fail(ErrorCode::kIo, label + ": the reader returned " + std::to_string(got) + " bytes of " + name + " at byte " +
                               std::to_string(at) + " (" + std::to_string(want) + " expected)");
    at += static_cast<uint64_t>(got);
    bytes.resize(static_cast<size_t>(at));
  }
  return bytes;
}

c2g2_model* new_model_handle(std::shared_ptr<const GestureModel> model) {
  auto* handle = new c2g2_model;
  handle->manifest_json = model_pack_manifest_to_json(model->manifest());
  handle->model = std::move(model);
  return handle;
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_model_load_from_file(const char* pack_dir, c2g2_model** out_model) {
  return guarded("c2g2_model_load_from_file", [&] {
    require(pack_dir, "pack_dir");
    require(out_model, "out_model");
    *out_model = new_model_handle(GestureModel::load(pack_dir));
  });
}

C2G2_API c2g2_status c2g2_model_load_from_memory(const char* manifest_json, size_t manifest_size, const void* weights,
                                                 size_t weights_size, const char* label, c2g2_model** out_model) {
  return guarded("c2g2_model_load_from_memory", [&] {
    require(manifest_json, "manifest_json");
    require(weights, "weights");
    require(out_model, "out_model");
    const std::string name = label ? label : "model pack in memory";
    *out_model = new_model_handle(GestureModel::load_from_memory(
        std::string(manifest_json, manifest_size), std::string(static_cast<const char*>(weights), weights_size), name));
  });
}

C2G2_API c2g2_status c2g2_model_load_from_reader(const c2g2_model_reader* reader, const char* label,
                                                 c2g2_model** out_model) {
  return guarded("c2g2_model_load_from_reader", [&] {
    require(reader, "reader");
    require(out_model, "out_model");
    require_struct_size(reader->struct_size, C2G2_STRUCT_MODEL_READER, "reader");
    require(reader->size, "reader->size");
    require(reader->read, "reader->read");
    const std::string name = label ? label : "model pack from a reader";
    std::string manifest = read_through(*reader, "manifest.json", ModelPackManifest::kMaxFileBytes, name);
    std::string weights = read_through(*reader, "weights.safetensors", SafetensorsFile::kMaxFileBytes, name);
    *out_model = new_model_handle(GestureModel::load_from_memory(manifest, std::move(weights), name));
  });
}

C2G2_API void c2g2_model_destroy(c2g2_model* model) { destroy_handle(model); }

C2G2_API c2g2_status c2g2_model_name(const c2g2_model* model, const char** out_name) {
  return get_property("c2g2_model_name", model, "model", out_name,
                      [](const c2g2_model& m) { return m.model->manifest().name.c_str(); });
}

C2G2_API c2g2_status c2g2_model_skeleton(const c2g2_model* model, const char** out_skeleton) {
  return get_property("c2g2_model_skeleton", model, "model", out_skeleton,
                      [](const c2g2_model& m) { return m.model->manifest().skeleton.c_str(); });
}

C2G2_API c2g2_status c2g2_model_fps(const c2g2_model* model, double* out_fps) {
  return get_property("c2g2_model_fps", model, "model", out_fps,
                      [](const c2g2_model& m) { return m.model->manifest().fps; });
}

C2G2_API c2g2_status c2g2_model_pose_dim(const c2g2_model* model, int32_t* out_pose_dim) {
  return get_property("c2g2_model_pose_dim", model, "model", out_pose_dim,
                      [](const c2g2_model& m) { return static_cast<int32_t>(m.model->manifest().pose_dim); });
}

C2G2_API c2g2_status c2g2_model_seed_frame_count(const c2g2_model* model, int32_t* out_frames) {
  return get_property("c2g2_model_seed_frame_count", model, "model", out_frames,
                      [](const c2g2_model& m) { return static_cast<int32_t>(m.model->manifest().n_pre_poses); });
}

C2G2_API c2g2_status c2g2_model_has_speaker_decoder(const c2g2_model* model, int32_t* out_has) {
  return get_property("c2g2_model_has_speaker_decoder", model, "model", out_has,
                      [](const c2g2_model& m) { return m.model->has_speaker_decoder() ? 1 : 0; });
}

C2G2_API c2g2_status c2g2_model_guidance_scale(const c2g2_model* model, double* out_scale) {
  return get_property("c2g2_model_guidance_scale", model, "model", out_scale,
                      [](const c2g2_model& m) { return m.model->manifest().guidance_scale; });
}

C2G2_API c2g2_status c2g2_model_parameter_count(const c2g2_model* model, int64_t* out_parameters) {
  return get_property("c2g2_model_parameter_count", model, "model", out_parameters,
                      [](const c2g2_model& m) { return m.model->parameter_count(); });
}

C2G2_API void c2g2_option_limits_init(c2g2_option_limits* limits) {
  if (!limits) return;
  std::memset(limits, 0, sizeof *limits);
  limits->struct_size = sizeof *limits;
}

C2G2_API c2g2_status c2g2_model_option_limits(const c2g2_model* model, c2g2_option_limits* out_limits) {
  return guarded("c2g2_model_option_limits", [&] {
    require_handle(model, "model");
    require(out_limits, "out_limits");
    const OptionDefaults d = option_defaults(model->model->manifest());
    c2g2_option_limits l;
    c2g2_option_limits_init(&l);
    l.default_sampler = d.sampler == SamplerKind::kDdim ? C2G2_SAMPLER_DDIM : C2G2_SAMPLER_DDPM;
    l.max_threads = kMaxThreads;
    l.default_ddpm_steps = d.ddpm_steps;
    l.max_ddpm_steps = kMaxSamplerSteps;
    l.default_ddim_steps = d.ddim_steps;
    l.max_ddim_steps = d.max_ddim_steps;
    l.default_ddim_eta = d.ddim_eta;
    l.max_ddim_eta = kMaxDdimEta;
    l.default_guidance_scale = d.guidance_scale;
    l.max_guidance_scale = kMaxGuidanceScale;
    l.default_seed = d.seed;
    l.default_pin_radius = kDefaultPinRadius;
    l.min_pin_radius = kMinPinRadius;
    l.max_pin_radius = kMaxPinRadius;
    write_struct(out_limits, l, C2G2_STRUCT_OPTION_LIMITS, "out_limits");
  });
}

C2G2_API c2g2_status c2g2_model_manifest_json(const c2g2_model* model, const char** out_json) {
  return get_property("c2g2_model_manifest_json", model, "model", out_json,
                      [](const c2g2_model& m) { return m.manifest_json.c_str(); });
}

}  // extern "C"
