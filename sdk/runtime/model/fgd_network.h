// A trained FGD feature network on disk: a directory with manifest.json
// ("c2g2-fgd-network", assets_schema/fgd_network.schema.json) and
// weights.safetensors ("encoder.*", optionally "decoder.*"). `c2g2 train fgd`
// writes one; tools/convert/convert_official_fgd.py makes one from the
// official evaluators' checkpoints.
#pragma once

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "model/fgd_autoencoder.h"

namespace c2g2::model {

struct FgdNetworkManifest {
  static constexpr const char* kFormat = "c2g2-fgd-network";
  static constexpr int kFormatVersion = 1;
  std::string name;
  std::string skeleton;  // "ted_expressive" | "ted_gesture"
  int64_t pose_dim = 126;
  int64_t frames = 34;
  int64_t feature_dim = 32;
  std::vector<float> mean_dir_vec;  // the model space the network was trained in
  nlohmann::json provenance = nlohmann::json::object();
};

struct FgdNetwork {
  FgdNetworkManifest manifest;
  FgdEncoder encoder{nullptr};  // evaluation mode

  // Features of clips in model space (B×T×D → B×F), in batches.
  torch::Tensor features(const torch::Tensor& clips, int64_t batch = 256);
};

void save_fgd_network(const FgdNetworkManifest& manifest, FgdAutoencoderImpl& autoencoder, const std::string& dir);
std::shared_ptr<FgdNetwork> load_fgd_network(const std::string& dir);

}  // namespace c2g2::model
