// Model packs: strict loading of the official state-dict layout, round trips,
// and clear errors for incomplete or foreign weights.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "golden_pack.h"
#include "golden_tensors.h"
#include "io/atomic_file.h"
#include "model/model_pack.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using model::ModelDims;

struct ManifestEntry {
  std::vector<int64_t> shape;
  std::string dtype;
};
using KeyMap = std::map<std::string, ManifestEntry>;

KeyMap manifest_keys(const std::string& golden_dir, const std::string& module) {
  std::ifstream in(golden_dir + "/manifest_" + module + ".json");
  const auto j = nlohmann::json::parse(in);
  KeyMap keys;
  for (const auto& e : j.at("state_dict"))
    keys[e.at("key").get<std::string>()] = {e.at("shape").get<std::vector<int64_t>>(), e.at("dtype").get<std::string>()};
  return keys;
}

KeyMap module_keys(const torch::nn::Module& m, const std::string& prefix = "") {
  KeyMap keys;
  auto add = [&](const std::string& k, const torch::Tensor& t) {
    keys[prefix + k] = {t.sizes().vec(), t.scalar_type() == torch::kInt64 ? "int64" : "float32"};
  };
  for (const auto& p : m.named_parameters(true)) add(p.key(), p.value());
  for (const auto& b : m.named_buffers(true)) add(b.key(), b.value());
  return keys;
}

::testing::AssertionResult same_layout(const KeyMap& ours, const KeyMap& official) {
  std::string problems;
  for (const auto& [k, e] : official) {
    auto it = ours.find(k);
    if (it == ours.end()) problems += " missing:" + k;
    else if (it->second.shape != e.shape || it->second.dtype != e.dtype) problems += " shape/dtype:" + k;
  }
  for (const auto& [k, e] : ours)
    if (!official.count(k)) problems += " extra:" + k;
  if (problems.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << problems.substr(0, 2000);
}

TEST(ModelPackLayout, ModulesHaveTheOfficialStateDictKeysAndShapes) {
  C2G2_GOLDEN_OR_SKIP(dir);
  const ModelDims dims = ModelDims::ted_expressive();
  model::VqVae vq(dims);
  model::SpeakerVqVae srd(dims);
  model::LatentDiffusion ldm(dims);
  model::AudioEncoder audio;
  EXPECT_TRUE(same_layout(module_keys(*vq), manifest_keys(dir, "vqvae")));
  EXPECT_TRUE(same_layout(module_keys(*srd), manifest_keys(dir, "srd")));
  EXPECT_TRUE(same_layout(module_keys(*audio), manifest_keys(dir, "audio_encoder")));
  EXPECT_TRUE(same_layout(module_keys(*ldm->diffusion_net->net), manifest_keys(dir, "noise_predictor")));
  // PoseLatentDiffusion registers the VQ-VAE three times; we keep one copy.
  KeyMap wrapper = module_keys(*ldm);
  for (const auto& [k, e] : module_keys(*vq)) {
    wrapper["vqvae." + k] = e;
    wrapper["diffusion_net.vqvae." + k] = e;
  }
  for (const auto& [k, e] : module_keys(*vq->encoder)) wrapper["encoder." + k] = e;
  EXPECT_TRUE(same_layout(wrapper, manifest_keys(dir, "pose_latent_diffusion")));
}

// An official-layout pack with every key of the official checkpoints (mid
// blocks and discriminator included), filled with random values.
std::string official_layout_weights(const std::string& golden_dir, const std::string& drop = "",
                                    const std::string& extra = "", const std::string& reshape = "") {
  std::vector<TensorToWrite> entries;
  std::vector<torch::Tensor> keep;
  auto add_group = [&](const KeyMap& keys, const std::string& prefix, const std::vector<std::string>& skip) {
    for (const auto& [k, e] : keys) {
      bool skipped = false;
      for (const auto& s : skip) skipped |= k.rfind(s, 0) == 0;
      if (skipped || prefix + k == drop) continue;
      std::vector<int64_t> shape = e.shape;
      if (prefix + k == reshape) shape.back() += 1;
      torch::Tensor t = e.dtype == "int64" ? torch::zeros(shape, torch::kInt64) : torch::randn(shape);
      if (k.find("running_var") != std::string::npos) t = t.abs() + 0.5;
      keep.push_back(t);
      entries.push_back({prefix + k, e.dtype == "int64" ? DType::kI64 : DType::kF32, shape, t.data_ptr()});
    }
  };
  add_group(manifest_keys(golden_dir, "pose_latent_diffusion"), "", {"vqvae.", "diffusion_net.vqvae.", "encoder."});
  add_group(manifest_keys(golden_dir, "vqvae"), "vqvae.", {});
  add_group(manifest_keys(golden_dir, "srd"), "srd.", {});
  // A real schedule, since the loader checks it against the manifest.
  model::VarianceSchedule sched(500);
  for (auto& e : entries)
    if (e.name.rfind("diffusion_net.var_sched.", 0) == 0)
      e.data = sched->named_buffers()[e.name.substr(24)].data_ptr();
  float one = 1;
  if (!extra.empty()) entries.push_back({extra, DType::kF32, {1}, &one});
  return encode_safetensors(entries, {});
}

TEST(ModelPackLoading, OfficialCheckpointLayoutLoadsStrictly) {
  C2G2_GOLDEN_OR_SKIP(dir);
  const std::string manifest = model_pack_manifest_to_json(test::golden_manifest(dir));
  auto pack = model::load_model_pack_from_memory(manifest, official_layout_weights(dir), "official");
  EXPECT_TRUE(pack->srd);
  auto expect_failure = [&](std::string weights, const std::string& needle) {
    try {
      model::load_model_pack_from_memory(manifest, std::move(weights), "official");
      ADD_FAILURE() << "loaded although " << needle;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_failure(official_layout_weights(dir, "diffusion_net.net.blocks.3.attn.qkv.weight"),
                 "diffusion_net.net.blocks.3.attn.qkv.weight");
  expect_failure(official_layout_weights(dir, "srd.decoder.emb.conv1.bias"), "srd.decoder.emb.conv1.bias");
  expect_failure(official_layout_weights(dir, "", "vqvae.encoder.extra_head.weight"), "vqvae.encoder.extra_head.weight");
  expect_failure(official_layout_weights(dir, "", "", "vqvae.quantize.codebook"), "vqvae.quantize.codebook");
}

// Saves `original`, loads it back and checks that the VQ-VAE and the audio
// encoder give bit-identical outputs.
void expect_save_and_load_round_trip(model::ModelPack& original) {
  torch::NoGradGuard no_grad;
  const std::string pack_dir = test::temp_dir("pack") + "/p";
  model::save_model_pack(original, pack_dir);
  auto loaded = model::load_model_pack(pack_dir);
  EXPECT_EQ(loaded->manifest.name, original.manifest.name);
  EXPECT_EQ(loaded->manifest.mean_dir_vec, original.manifest.mean_dir_vec);
  torch::Tensor x = torch::randn({1, 34, 126}) * 0.1;
  EXPECT_TRUE(test::all_close(loaded->vqvae->decode(loaded->vqvae->quantize_latent(loaded->vqvae->encode(x)).quantized),
                              original.vqvae->decode(original.vqvae->quantize_latent(original.vqvae->encode(x)).quantized),
                              0, 0));
  torch::Tensor wav = torch::randn({1, 36267}) * 0.1;
  EXPECT_TRUE(test::all_close(loaded->ldm->audio_encoder(wav), original.ldm->audio_encoder(wav), 0, 0));
}

TEST(ModelPackLoading, SaveAndLoadRoundTripPreservesOutputs) {
  C2G2_GOLDEN_OR_SKIP(dir);
  expect_save_and_load_round_trip(*test::golden_model_pack(dir));
}

// The same on the shipped pack (models/default), which needs no ../shared.
TEST(ModelPackLoading, TheShippedPacksSaveAndLoadRoundTripPreservesOutputs) {
  expect_save_and_load_round_trip(*model::load_model_pack(test::default_model_dir()));
}

TEST(ModelPackLoading, BadPacksGiveClearErrors) {
  const std::string root = test::temp_dir("badpack");
  EXPECT_THROW(model::load_model_pack(root + "/absent"), Error);
  write_file_atomic(root + "/manifest.json", std::string("{\"format\": \"something-else\"}"));
  try {
    model::load_model_pack(root);
    ADD_FAILURE() << "foreign manifest accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
  ModelPackManifest m;
  m.name = "x";
  m.skeleton = "ted_expressive";
  m.mean_dir_vec.assign(126, 0.f);
  write_file_atomic(root + "/manifest.json", model_pack_manifest_to_json(m));
  write_file_atomic(root + "/weights.safetensors", std::string("garbage"));
  try {
    model::load_model_pack(root);
    ADD_FAILURE() << "garbage weights accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find("weights.safetensors"), std::string::npos) << e.what();
  }
}

TEST(ModelPackManifest, RejectsInconsistentFields) {
  ModelPackManifest m;
  m.name = "x";
  m.skeleton = "ted_expressive";
  m.mean_dir_vec.assign(126, 0.f);
  const std::string good = model_pack_manifest_to_json(m);
  EXPECT_NO_THROW(parse_model_pack_manifest(good, "m.json"));
  auto j = nlohmann::json::parse(good);
  auto expect_bad = [](const nlohmann::json& doc, const std::string& field) {
    try {
      parse_model_pack_manifest(doc.dump(), "m.json");
      ADD_FAILURE() << "accepted bad " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  auto bad = j;
  bad["pose_dim"] = 27;
  expect_bad(bad, "pose_dim");
  bad = j;
  bad["mean_dir_vec"].erase(0);
  expect_bad(bad, "mean_dir_vec");
  bad = j;
  bad["diffusion"]["schedule"]["num_steps"] = "500";
  expect_bad(bad, "diffusion.schedule.num_steps");
  bad = j;
  bad["sampler_defaults"]["steps"] = 501;
  expect_bad(bad, "sampler_defaults.steps");
  bad = j;
  bad.erase("srd");
  expect_bad(bad, "srd");
  bad = j;
  bad["mean_dir_vec"][3] = nullptr;
  expect_bad(bad, "mean_dir_vec");
}

}  // namespace
}  // namespace c2g2
