#include "engine/gesture_engine.h"

#include <torch/torch.h>

#include <thread>

#include "core/error.h"
#include "model/model_pack.h"
#include "sampler/take_generator.h"
#include "sampler/window_sampler.h"

namespace c2g2 {
namespace {

Motion to_motion(const GestureModel& model, const torch::Tensor& frames, DirRepresentation representation,
                 const GenerationOptions& options, const std::string& mode) {
  Motion m;
  m.skeleton = model.skeleton();
  m.representation = representation;
  m.fps = model.manifest().fps;
  m.frames = frames.size(0);
  torch::Tensor c = frames.contiguous();
  m.dirs.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  m.provenance = {{"generator", "c2g2 " + mode},
                  {"model", model.manifest().name},
                  {"sampler", options.sampler == SamplerKind::kDdim ? "ddim" : "ddpm"},
                  {"steps", std::to_string(sampler::sampler_steps(model.pack(), options))},
                  {"guidance_scale", std::to_string(sampler::sampler_guidance_scale(model.pack(), options))},
                  {"seed", std::to_string(options.seed)},
                  {"as_run", options.as_run ? "true" : "false"}};
  if (options.sampler == SamplerKind::kDdim) m.provenance["ddim_eta"] = std::to_string(options.ddim_eta);
  return m;
}

GenerationResult package(const GestureModel& model, const sampler::TakeResult& take, const GenerationOptions& options,
                         const std::string& mode) {
  GenerationResult r;
  torch::Tensor unit = take.dir_vec + model.pack().mean_dir_vec;
  r.unit = to_motion(model, unit, DirRepresentation::kUnit, options, mode);
  if (take.real) r.real = to_motion(model, *take.real, DirRepresentation::kRealLength, options, mode);
  r.sampled_windows = take.sampled_windows;
  return r;
}

// libtorch starts with one intra-op thread here; every run sets the count
// explicitly (0 = all cores).
struct ThreadScope {
  explicit ThreadScope(const GenerationOptions& o) { set_compute_threads(o.threads); }
};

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

GenerationResult generate(const GestureModel& model, const Waveform& speech, const GenerationOptions& options) {
  require_trained_diffusion(model.manifest(), "model pack '" + model.manifest().name + "'");
  ThreadScope threads(options);
  return package(model, sampler::generate_take(model.pack(), speech, options), options, "generate");
}

GenerationResult inbetween(const GestureModel& model, const Waveform& speech, const Motion& keep, int64_t begin,
                           int64_t end, const GenerationOptions& options) {
  require_trained_diffusion(model.manifest(), "model pack '" + model.manifest().name + "'");
  ThreadScope threads(options);
  keep.validate("kept motion");
  if (keep.skeleton != model.skeleton() || keep.representation != DirRepresentation::kUnit)
    fail(ErrorCode::kInvalidArgument, "the kept motion must be a unit-length " + model.manifest().skeleton +
                                          " motion (as written by c2g2 generate)");
  torch::Tensor kept = torch::from_blob(const_cast<float*>(keep.dirs.data()), {keep.frames, model.manifest().pose_dim},
                                        torch::kFloat32)
                           .clone() -
                       model.pack().mean_dir_vec;
  auto r = package(model, sampler::inbetween_take(model.pack(), speech, kept, begin, end, options), options, "inbetween");
  r.unit.provenance["inbetween"] = std::to_string(begin) + ":" + std::to_string(end);
  return r;
}

void set_compute_threads(int threads) {
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(n);
}

int compute_threads() { return at::get_num_threads(); }

}  // namespace c2g2
