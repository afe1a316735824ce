// A loaded model pack: the three C2G2 stages plus the manifest that describes
// them. Immutable after loading, so one instance serves many sessions.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>

#include "io/model_pack_manifest.h"
#include "model/latent_diffusion.h"
#include "model/model_dims.h"
#include "model/speaker_decoder.h"
#include "model/vqvae.h"

namespace c2g2::model {

struct ModelPack {
  ModelPackManifest manifest;
  ModelDims dims;
  VqVae vqvae{nullptr};
  LatentDiffusion ldm{nullptr};
  SpeakerVqVae srd{nullptr};    // null when the pack has no speaker decoder
  torch::Tensor mean_dir_vec;   // pose_dim

  // Fresh, randomly initialised modules with the manifest's widths.
  static std::shared_ptr<ModelPack> create(const ModelPackManifest& manifest);
};

ModelDims dims_from_manifest(const ModelPackManifest& manifest);

// Weight keys: "vqvae.<VQModel key>", the latent-diffusion keys as in the
// official PoseLatentDiffusion state dict ("audio_encoder.", "null_cond_emb",
// "diffusion_net.") without its duplicated VQ-VAE copies, and
// "srd.<CondVQModel key>". Never-executed blocks (mid blocks, the PatchGAN
// discriminator) may be left out; everything else must be present, and no
// unknown tensor may be.
std::shared_ptr<ModelPack> load_model_pack(const std::string& pack_dir);
std::shared_ptr<ModelPack> load_model_pack_from_memory(const std::string& manifest_json, std::string weights,
                                                       const std::string& label);
// Writes manifest.json and weights.safetensors; each file is written atomically.
void save_model_pack(const ModelPack& pack, const std::string& pack_dir);

}  // namespace c2g2::model
