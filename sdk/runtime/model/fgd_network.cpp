#include "model/fgd_network.h"

#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_fields.h"
#include "io/safetensors.h"
#include "model/state_dict.h"
#include "motion/skeleton.h"

namespace c2g2::model {
namespace {

constexpr uint64_t kMaxManifestBytes = 1 << 20;

std::string manifest_path(const std::string& dir) { return (std::filesystem::path(dir) / "manifest.json").string(); }
std::string weights_path(const std::string& dir) {
  return (std::filesystem::path(dir) / "weights.safetensors").string();
}

FgdNetworkManifest parse_manifest(const std::string& text, const std::string& label) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // not std::exception: bad_alloc is no parse error
    fail(ErrorCode::kParse, label + ": not valid JSON (" + e.what() + ")");
  }
  if (!root.is_object()) fail(ErrorCode::kParse, label + ": must be a JSON object");
  JsonFields f(label);
  if (f.string(root, "format", "format") != FgdNetworkManifest::kFormat)
    f.bad("format", std::string("must be \"") + FgdNetworkManifest::kFormat + "\"");
  if (f.integer(root, "format_version", "format_version", 1, 1000) != FgdNetworkManifest::kFormatVersion)
    f.bad("format_version", "is not " + std::to_string(FgdNetworkManifest::kFormatVersion));
  FgdNetworkManifest m;
  m.name = f.string(root, "name", "name");
  m.skeleton = f.string(root, "skeleton", "skeleton");
  const auto kind = find_skeleton_kind(m.skeleton);
  if (!kind) f.bad("skeleton", "is \"" + m.skeleton + "\"; known skeletons: " + known_skeleton_names());
  m.pose_dim = skeleton_spec(*kind).dir_vec_width();
  if (f.integer(root, "pose_dim", "pose_dim", 1, 4096) != m.pose_dim)
    f.bad("pose_dim", "does not match the skeleton");
  m.frames = f.integer(root, "frames", "frames", 16, 4096);
  m.feature_dim = f.integer(root, "feature_dim", "feature_dim", 1, 4096);
  m.mean_dir_vec = f.floats(root, "mean_dir_vec", "mean_dir_vec", m.pose_dim);
  if (root.contains("provenance")) m.provenance = f.object(root, "provenance", "provenance");
  return m;
}

}  // namespace

torch::Tensor FgdNetwork::features(const torch::Tensor& clips, int64_t batch) {
  torch::NoGradGuard no_grad;
  if (clips.dim() != 3 || clips.size(1) != manifest.frames || clips.size(2) != manifest.pose_dim)
    fail(ErrorCode::kInvalidArgument, "FGD network '" + manifest.name + "': clips must be N×" +
                                          std::to_string(manifest.frames) + "×" + std::to_string(manifest.pose_dim));
  std::vector<torch::Tensor> out;
  for (int64_t b = 0; b < clips.size(0); b += batch)
    out.push_back(encoder->forward(clips.slice(0, b, std::min(clips.size(0), b + batch))));
  return torch::cat(out);
}

void save_fgd_network(const FgdNetworkManifest& m, FgdAutoencoderImpl& autoencoder, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(ErrorCode::kIo, dir + ": cannot create directory: " + ec.message());
  std::vector<TensorToWrite> entries;
  std::vector<torch::Tensor> keep;
  collect_tensors(autoencoder, "", {}, entries, keep);
  write_safetensors(weights_path(dir), entries, {{"format", FgdNetworkManifest::kFormat}});
  nlohmann::ordered_json j;
  j["format"] = FgdNetworkManifest::kFormat;
  j["format_version"] = FgdNetworkManifest::kFormatVersion;
  j["name"] = m.name;
  j["skeleton"] = m.skeleton;
  j["pose_dim"] = m.pose_dim;
  j["frames"] = m.frames;
  j["feature_dim"] = m.feature_dim;
  j["mean_dir_vec"] = m.mean_dir_vec;
  j["provenance"] = m.provenance;
  write_file_atomic(manifest_path(dir), j.dump(2) + "\n");
}

std::shared_ptr<FgdNetwork> load_fgd_network(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    fail(ErrorCode::kIo, dir + ": not an FGD network directory (expected manifest.json and weights.safetensors)");
  auto net = std::make_shared<FgdNetwork>();
  net->manifest = parse_manifest(read_file(manifest_path(dir), kMaxManifestBytes), manifest_path(dir));
  const auto& m = net->manifest;
  FgdAutoencoder ae(m.pose_dim, m.frames, m.feature_dim);
  SafetensorsFile weights = SafetensorsFile::open(weights_path(dir));
  StateDictLoader loader(weights);
  loader.load(*ae->encoder, "encoder.");
  loader.expect_all_used_under("encoder.");
  net->encoder = ae->encoder;
  net->encoder->eval();
  return net;
}

}  // namespace c2g2::model
