#include "golden_pack.h"

#include "io/safetensors.h"
#include "model/model_pack.h"
#include "model/state_dict.h"
#include "test_paths.h"

namespace c2g2::test {

ModelPackManifest golden_manifest(const std::string& golden_dir) {
  ModelPackManifest m;
  m.name = "golden-random-weights";
  m.skeleton = "ted_expressive";
  m.has_srd = true;
  m.mean_dir_vec = SafetensorsFile::open(golden_dir + "/sampler_500.safetensors").floats("const.mean_dir_vec");
  m.provenance = {{"source", "../shared/golden (official implementation, random weights)"}};
  m.licence = "test data";
  return m;
}

std::shared_ptr<model::ModelPack> golden_model_pack(const std::string& golden_dir) {
  auto pack = model::ModelPack::create(golden_manifest(golden_dir));
  const auto vq = SafetensorsFile::open(golden_dir + "/vqvae.safetensors");
  const auto np = SafetensorsFile::open(golden_dir + "/noise_predictor.safetensors");
  const auto srd = SafetensorsFile::open(golden_dir + "/srd.safetensors");
  const std::vector<std::string> unexecuted = {"encoder.mid.", "decoder.mid.", "loss.discriminator."};
  model::StateDictLoader(vq).load(*pack->vqvae, "model.", unexecuted);
  model::StateDictLoader np_loader(np);
  np_loader.load(*pack->ldm, "model.");
  np_loader.expect_all_used_under("model.");
  model::StateDictLoader(srd).load(*pack->srd, "model.",
                                   {"encoder.", "quant_conv.", "decoder.mid.", "loss.discriminator."});
  // The SRD fine-tune copies the encoder and quant_conv from the VQ-VAE.
  model::StateDictLoader vq_again(vq);
  vq_again.load(*pack->srd->encoder, "model.encoder.", {"mid."});
  vq_again.load(*pack->srd->quant_conv, "model.quant_conv.");
  pack->vqvae->eval();
  pack->ldm->eval();
  pack->srd->eval();
  return pack;
}

std::string write_golden_pack(const std::string& golden_dir) {
  const std::string dir = temp_dir("golden_pack") + "/golden.c2g2";
  model::save_model_pack(*golden_model_pack(golden_dir), dir);
  return dir;
}

}  // namespace c2g2::test
