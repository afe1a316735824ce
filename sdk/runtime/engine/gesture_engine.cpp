#include "engine/gesture_engine.h"

#include <torch/torch.h>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "model/model_pack.h"
#include "sampler/compute_threads_scope.h"
#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"
#include "sampler/take_generator.h"

namespace c2g2 {
namespace {

Motion to_motion(const GestureModel& model, const torch::Tensor& frames, DirRepresentation representation,
                 const GenerationPlan& plan, const std::string& mode) {
  Motion m;
  m.skeleton = model.skeleton();
  m.representation = representation;
  m.fps = model.manifest().fps;
  m.frames = frames.size(0);
  torch::Tensor c = frames.contiguous();
  m.dirs.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  m.provenance = {{"generator", "c2g2 " + mode},
                  {"model", model.manifest().name},
                  {"sampler", plan.sampler == SamplerKind::kDdim ? "ddim" : "ddpm"},
                  {"steps", std::to_string(plan.steps)},
                  {"guidance_scale", std::to_string(plan.guidance_scale)},
                  {"seed", std::to_string(plan.seed)},
                  {"as_run", plan.as_run ? "true" : "false"},
                  {"device", compute_device_name(plan.device)},
                  {"kernels", planned_kernels(plan.device, plan.fast_kernels, plan.kernel_isa)},
                  {"precision", precision_name(plan.precision)}};
  if (plan.sampler == SamplerKind::kDdim) m.provenance["ddim_eta"] = std::to_string(plan.ddim_eta);
  // The last line of defence: every input was checked where it entered, so
  // NaN or absurd output is the model's fault, not the output file's.
  if (auto problem = m.first_problem())
    fail(ErrorCode::kModelIncompatible, "model pack '" + model.manifest().name + "' produced an unusable " +
                                            representation_name(representation) + " motion (" + *problem +
                                            "); its weights or statistics are damaged");
  return m;
}

GenerationResult package(const GestureModel& model, const sampler::TakeResult& take, const GenerationPlan& plan,
                         const std::string& mode) {
  GenerationResult r;
  torch::Tensor unit = take.dir_vec + model.pack().mean_dir_vec;
  r.unit = to_motion(model, unit, DirRepresentation::kUnit, plan, mode);
  if (take.real) r.real = to_motion(model, *take.real, DirRepresentation::kRealLength, plan, mode);
  r.sampled_windows = take.sampled_windows;
  r.threads = plan.threads;
  return r;
}

}  // namespace

std::shared_ptr<const GestureModel> GestureModel::load(const std::string& pack_dir) {
  return std::make_shared<const GestureModel>(model::load_model_pack(pack_dir));
}

std::shared_ptr<const GestureModel> GestureModel::load_from_memory(const std::string& manifest_json,
                                                                   std::string weights, const std::string& label) {
  return std::make_shared<const GestureModel>(model::load_model_pack_from_memory(manifest_json, std::move(weights), label));
}

GestureModel::GestureModel(std::shared_ptr<model::ModelPack> pack) : pack_(std::move(pack)) {}

const ModelPackManifest& GestureModel::manifest() const { return pack_->manifest; }

SkeletonKind GestureModel::skeleton() const { return skeleton_kind_from_name(pack_->manifest.skeleton); }

bool GestureModel::has_speaker_decoder() const { return static_cast<bool>(pack_->srd); }

int64_t GestureModel::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : pack_->vqvae->parameters()) n += p.numel();
  for (const auto& p : pack_->ldm->parameters()) n += p.numel();
  if (pack_->srd)
    for (const auto& p : pack_->srd->parameters()) n += p.numel();
  return n;
}

void check_speech(const Waveform& speech) {
  if (speech.sample_rate != kSpeechSampleRate)
    fail(ErrorCode::kInvalidArgument, "audio must be 16 kHz mono (got " + std::to_string(speech.sample_rate) + " Hz)");
  if (speech.samples.empty()) fail(ErrorCode::kInvalidArgument, "audio is empty");
  check_samples(speech.samples.data(), speech.size(), speech.sample_rate, "audio");
}

GenerationPlan plan_run(const GestureModel& model, const Waveform& speech, const GenerationOptions& options) {
  check_speech(speech);
  require_trained_diffusion(model.manifest(), "model pack '" + model.manifest().name + "'");
  return plan_generation(model.manifest(), model.has_speaker_decoder(), options,
                         take_frame_count(window_count(speech.size())));
}

GenerationResult generate(const GestureModel& model, const Waveform& speech, const GenerationOptions& options) {
  const GenerationPlan plan = plan_run(model, speech, options);
  sampler::ComputeThreadsScope threads(plan.threads);
  return package(model, sampler::generate_take(model.pack(), speech, plan, options.progress), plan, "generate");
}

GenerationResult inbetween(const GestureModel& model, const Waveform& speech, const Motion& keep, int64_t begin,
                           int64_t end, const GenerationOptions& options) {
  const GenerationPlan plan = plan_run(model, speech, options);
  keep.validate("kept motion");
  if (keep.skeleton != model.skeleton() || keep.representation != DirRepresentation::kUnit)
    fail(ErrorCode::kInvalidArgument, "the kept motion must be a unit-length " + model.manifest().skeleton +
                                          " motion (as written by c2g2 generate)");
  sampler::ComputeThreadsScope threads(plan.threads);
  torch::Tensor kept = torch::from_blob(const_cast<float*>(keep.dirs.data()), {keep.frames, model.manifest().pose_dim},
                                        torch::kFloat32)
                           .clone() -
                       model.pack().mean_dir_vec;
  auto r = package(model, sampler::inbetween_take(model.pack(), speech, kept, begin, end, plan, options.progress), plan,
                   "inbetween");
  r.unit.provenance["inbetween"] = std::to_string(begin) + ":" + std::to_string(end);
  return r;
}

std::vector<float> checked_reference(const GestureModel& model, const SpeakerProfile& speaker) {
  const ModelPackManifest& m = model.manifest();
  if (speaker.skeleton != model.skeleton())
    fail(ErrorCode::kInvalidArgument, speaker.name + ": skeleton " + skeleton_spec(speaker.skeleton).name +
                                          " does not match the model's " + m.skeleton);
  check_reference_frame(m, model.has_speaker_decoder(), speaker.bone_vectors);
  speaker.validate(speaker.name);
  return speaker.bone_vectors;
}

int compute_threads() { return at::get_num_threads(); }

}  // namespace c2g2
