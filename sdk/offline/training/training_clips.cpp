#include "training/training_clips.h"

#include "audio/audio_windows.h"
#include "core/error.h"
#include "synthetic/random.h"

namespace c2g2 {
namespace {

torch::Tensor floats_to_tensor(std::vector<float>& values, std::vector<int64_t> shape) {
  return torch::from_blob(values.data(), shape, torch::kFloat32).clone();
}

}  // namespace

torch::Tensor encode_frozen(const torch::Tensor& x, const std::function<torch::Tensor(const torch::Tensor&)>& encode) {
  constexpr int64_t kChunk = 256;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (int64_t begin = 0; begin < x.size(0); begin += kChunk)
    parts.push_back(encode(x.slice(0, begin, std::min(x.size(0), begin + kChunk))));
  return torch::cat(parts);
}

TrainingClips TrainingClips::select(const torch::Tensor& rows) const {
  TrainingClips out;
  out.dir_vec = dir_vec.index_select(0, rows);
  out.real = real.index_select(0, rows);
  if (audio.defined()) out.audio = audio.index_select(0, rows);
  out.speaker = speaker.index_select(0, rows);
  if (latent.defined()) out.latent = latent.index_select(0, rows);
  if (seed_latent.defined()) out.seed_latent = seed_latent.index_select(0, rows);
  if (audio_features.defined()) out.audio_features = audio_features.index_select(0, rows);
  return out;
}

TrainingClips TrainingClips::slice(int64_t begin, int64_t end) const {
  TrainingClips out;
  out.dir_vec = dir_vec.slice(0, begin, end);
  out.real = real.slice(0, begin, end);
  if (audio.defined()) out.audio = audio.slice(0, begin, end);
  out.speaker = speaker.slice(0, begin, end);
  if (latent.defined()) out.latent = latent.slice(0, begin, end);
  if (seed_latent.defined()) out.seed_latent = seed_latent.slice(0, begin, end);
  if (audio_features.defined()) out.audio_features = audio_features.slice(0, begin, end);
  return out;
}

TrainingClips TrainingClips::placed(const TrainingPlacement& placement) const {
  const auto place = [&](const torch::Tensor& t) {
    return t.defined() ? t.to(placement.device, placement.dtype) : t;
  };
  TrainingClips out;
  out.dir_vec = place(dir_vec);
  out.real = place(real);
  out.audio = place(audio);
  out.speaker = speaker.to(placement.device);
  out.latent = place(latent);
  out.seed_latent = place(seed_latent);
  out.audio_features = place(audio_features);
  return out;
}

TrainingClips load_training_clips(const std::string& dir, const ClipDatasetIndex& index, const std::string& split,
                                  bool with_audio) {
  const int64_t width = index.spec().dir_vec_width();
  std::vector<torch::Tensor> dirs, reals, audios, speakers;
  for (size_t s = 0; s < index.shards.size(); ++s) {
    if (index.shards[s].split != split) continue;
    ClipShard shard = read_clip_shard(dir, index, s);
    const int64_t n = shard.clips;
    dirs.push_back(floats_to_tensor(shard.dir_vec, {n, kWindowFrames, width}));
    reals.push_back(floats_to_tensor(shard.real, {n, kWindowFrames, width}));
    if (with_audio) audios.push_back(floats_to_tensor(shard.audio, {n, kTrainingClipSamples}));
    speakers.push_back(torch::tensor(shard.speaker, torch::kInt64));
  }
  if (dirs.empty()) fail(ErrorCode::kInvalidArgument, dir + ": the dataset has no '" + split + "' clips");
  TrainingClips clips;
  clips.dir_vec = torch::cat(dirs);
  clips.real = torch::cat(reals);
  if (with_audio) clips.audio = torch::cat(audios);
  clips.speaker = torch::cat(speakers);
  return clips;
}

std::vector<int64_t> epoch_order(int64_t n, uint64_t seed, int64_t epoch) {
  std::vector<int64_t> order(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) order[static_cast<size_t>(i)] = i;
  SyntheticRng rng(seed ^ (0xA0761D6478BD642Full * static_cast<uint64_t>(epoch + 1)));
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.index(i)]);
  return order;
}

}  // namespace c2g2
