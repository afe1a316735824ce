#include "model/model_pack.h"

#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/safetensors.h"
#include "model/layers.h"
#include "model/state_dict.h"

namespace c2g2::model {
namespace {

const std::vector<std::string> kUnexecuted = {"encoder.mid.", "decoder.mid.", "loss.discriminator."};

std::shared_ptr<ModelPack> load_from(const ModelPackManifest& manifest, const SafetensorsFile& weights) {
  const std::shared_ptr<ModelPack> pack = [&] {
    // The loader below checks that the file sets every weight.
    const WeightsFromFileScope from_file;
    return ModelPack::create(manifest);
  }();
  StateDictLoader loader(weights);
  loader.load(*pack->vqvae, "vqvae.", kUnexecuted);
  loader.load(*pack->ldm, "");
  if (pack->srd) loader.load(*pack->srd, "srd.", kUnexecuted);
  loader.expect_all_used();
  if (pack->ldm->diffusion_net->var_sched->num_steps != manifest.num_steps)
    fail(ErrorCode::kModelIncompatible, weights.label() + ": schedule length disagrees with the manifest");
  pack->vqvae->eval();
  pack->ldm->eval();
  if (pack->srd) pack->srd->eval();
  return pack;
}

}  // namespace

ModelDims dims_from_manifest(const ModelPackManifest& m) {
  ModelDims d;  // the widths the manifest does not record are the same for both skeletons
  d.pose_dim = m.pose_dim;
  d.frames = m.n_poses;
  d.seed_frames = m.n_pre_poses;
  d.vq_hidden = m.vq_hidden;
  d.latent_dim = m.latent_dim;
  d.codebook_size = m.codebook_size;
  d.speaker_dim = m.srd_cond_dim;
  d.diff_hidden = m.diff_hidden;
  d.diff_depth = m.diff_depth;
  d.diff_decoder_depth = m.diff_decoder_depth;
  d.diff_heads = m.diff_heads;
  return d;
}

std::shared_ptr<ModelPack> ModelPack::create(const ModelPackManifest& manifest) {
  auto pack = std::make_shared<ModelPack>();
  pack->manifest = manifest;
  pack->dims = dims_from_manifest(manifest);
  pack->vqvae = VqVae(pack->dims);
  pack->ldm = LatentDiffusion(pack->dims, manifest.num_steps);
  pack->ldm->time_input_scale = manifest.time_input_scale;
  pack->ldm->prediction = manifest.prediction;
  if (manifest.has_srd) pack->srd = SpeakerVqVae(pack->dims);
  pack->mean_dir_vec = torch::tensor(manifest.mean_dir_vec);
  return pack;
}

std::shared_ptr<ModelPack> load_model_pack(const std::string& pack_dir) {
  const ModelPackManifest manifest = read_model_pack_manifest(pack_dir);
  return load_from(manifest, SafetensorsFile::open(model_pack_paths(pack_dir).weights));
}

std::shared_ptr<ModelPack> load_model_pack_from_memory(const std::string& manifest_json, std::string weights,
                                                       const std::string& label) {
  const ModelPackManifest manifest = parse_model_pack_manifest(manifest_json, label + " (manifest)");
  return load_from(manifest, SafetensorsFile::from_bytes(std::move(weights), label + " (weights)"));
}

void save_model_pack(const ModelPack& pack, const std::string& pack_dir) {
  std::error_code ec;
  std::filesystem::create_directories(pack_dir, ec);
  if (ec) fail(ErrorCode::kIo, pack_dir + ": cannot create directory: " + ec.message());
  std::vector<TensorToWrite> entries;
  std::vector<torch::Tensor> keep_alive;
  collect_tensors(*pack.vqvae, "vqvae.", kUnexecuted, entries, keep_alive);
  collect_tensors(*pack.ldm, "", {}, entries, keep_alive);
  if (pack.srd) collect_tensors(*pack.srd, "srd.", kUnexecuted, entries, keep_alive);
  const ModelPackPaths paths = model_pack_paths(pack_dir);
  write_safetensors(paths.weights, entries, {{"format", ModelPackManifest::kFormat}});
  write_file_atomic(paths.manifest, model_pack_manifest_to_json(pack.manifest));
}

}  // namespace c2g2::model
