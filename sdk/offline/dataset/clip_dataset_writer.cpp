#include "dataset/clip_dataset_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/safetensors.h"
#include "motion/dir_vec.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

int64_t index_of(std::vector<std::string>& names, const std::string& name, const std::string& what) {
  if (name.empty()) fail(ErrorCode::kInvalidArgument, "clip dataset: empty " + what + " name");
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return it - names.begin();
  names.push_back(name);
  return int64_t(names.size()) - 1;
}

}  // namespace

ClipDatasetWriter::ClipDatasetWriter(std::string dir, SkeletonKind skeleton, MeanDirVecSource mean_source,
                                     std::vector<float> mean_dir_vec, int64_t clips_per_shard)
    : dir_(std::move(dir)), clips_per_shard_(clips_per_shard) {
  index_.skeleton = skeleton;
  index_.mean_source = mean_source;
  index_.mean_dir_vec = std::move(mean_dir_vec);
  if (index_.mean_dir_vec.size() != size_t(index_.spec().dir_vec_width()) ||
      !std::all_of(index_.mean_dir_vec.begin(), index_.mean_dir_vec.end(), [](float v) { return std::isfinite(v); }))
    fail(ErrorCode::kInvalidArgument, dir_ + ": mean_dir_vec needs " + std::to_string(index_.spec().dir_vec_width()) +
                                          " finite values for " + index_.spec().name);
  if (clips_per_shard_ < 1)
    fail(ErrorCode::kInvalidArgument, dir_ + ": clips per shard must be positive, got " + std::to_string(clips_per_shard));
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_empty(dir_, ec))
    fail(ErrorCode::kInvalidArgument, dir_ + ": the output directory exists and is not empty");
  fs::create_directories(dir_, ec);
  if (ec) fail(ErrorCode::kIo, dir_ + ": cannot create the directory (" + ec.message() + ")");
}

int64_t ClipDatasetWriter::speaker_id(const std::string& name) { return index_of(index_.speakers, name, "speaker"); }
int64_t ClipDatasetWriter::source_id(const std::string& file) { return index_of(index_.sources, file, "source"); }

void ClipDatasetWriter::add(const std::string& split, const SampledClip& clip, int64_t speaker, int64_t source) {
  if (finished_) fail(ErrorCode::kInvalidArgument, dir_ + ": clip added after finish()");
  const size_t width = size_t(index_.spec().dir_vec_width());
  const size_t floats = size_t(kWindowFrames) * width;
  if (!is_valid_split_name(split))
    fail(ErrorCode::kInvalidArgument, dir_ + ": split name '" + split + "' is not [a-z0-9_]{1,32}");
  if (clip.real.size() != floats || clip.audio.size() != size_t(kTrainingClipSamples))
    fail(ErrorCode::kInvalidArgument, dir_ + ": a clip needs " + std::to_string(floats) + " vector and " +
                                          std::to_string(kTrainingClipSamples) + " audio values, got " +
                                          std::to_string(clip.real.size()) + " and " + std::to_string(clip.audio.size()));
  if (speaker < 0 || speaker >= int64_t(index_.speakers.size()) || source < 0 ||
      source >= int64_t(index_.sources.size()) || clip.start_frame < 0)
    fail(ErrorCode::kInvalidArgument, dir_ + ": clip with an unknown speaker or source id, or a negative start frame");
  ClipShard& shard = pending_[split];
  std::vector<float> unit = clip.real;
  normalise_bones(index_.spec(), unit.data(), kWindowFrames);
  for (size_t i = 0; i < unit.size(); ++i) unit[i] -= index_.mean_dir_vec[i % width];
  shard.dir_vec.insert(shard.dir_vec.end(), unit.begin(), unit.end());
  shard.real.insert(shard.real.end(), clip.real.begin(), clip.real.end());
  shard.audio.insert(shard.audio.end(), clip.audio.begin(), clip.audio.end());
  shard.speaker.push_back(speaker);
  shard.source.push_back(source);
  shard.start_frame.push_back(clip.start_frame);
  if (++shard.clips == clips_per_shard_) flush(split);
}

void ClipDatasetWriter::flush(const std::string& split) {
  ClipShard& shard = pending_[split];
  if (shard.clips == 0) return;
  char name[32];
  std::snprintf(name, sizeof name, "clips-%05zu.safetensors", index_.shards.size());
  const int64_t n = shard.clips, width = index_.spec().dir_vec_width();
  write_safetensors(dir_ + "/" + name,
                    {{"dir_vec", DType::kF32, {n, kWindowFrames, width}, shard.dir_vec.data()},
                     {"real", DType::kF32, {n, kWindowFrames, width}, shard.real.data()},
                     {"audio", DType::kF32, {n, kTrainingClipSamples}, shard.audio.data()},
                     {"speaker", DType::kI64, {n}, shard.speaker.data()},
                     {"source", DType::kI64, {n}, shard.source.data()},
                     {"start_frame", DType::kI64, {n}, shard.start_frame.data()}},
                    {{"format", kClipShardFormat}, {"split", split}});
  index_.shards.push_back({name, split, n});
  shard = ClipShard{};
}

ClipDatasetIndex ClipDatasetWriter::finish(nlohmann::ordered_json provenance) {
  if (finished_) fail(ErrorCode::kInvalidArgument, dir_ + ": finish() called twice");
  for (const auto& entry : pending_) flush(entry.first);
  index_.provenance = std::move(provenance);
  write_file_atomic(dir_ + "/" + kClipDatasetIndexFile, encode_clip_dataset_index(index_).dump(1) + "\n");
  finished_ = true;
  return index_;
}

}  // namespace c2g2
