// The training-clip dataset format (docs/formats/clip_dataset.md): a
// directory holding dataset.json (schema assets_schema/clip_dataset.schema.json)
// and shards clips-NNNNN.safetensors, each of one split. Reading validates
// everything against the index before returning it and throws kParse errors
// naming the file and the problem.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dataset/mean_dir_vec.h"
#include "motion/skeleton.h"

namespace c2g2 {

class SafetensorsFile;

constexpr const char* kClipDatasetFormat = "c2g2-clip-dataset";
constexpr const char* kClipShardFormat = "c2g2-clip-dataset-shard";
constexpr int kClipDatasetVersion = 1;
constexpr const char* kClipDatasetIndexFile = "dataset.json";

struct ClipShardInfo {
  std::string file;   // clips-NNNNN.safetensors, relative to the dataset directory
  std::string split;  // "train", "val", "test" or another [a-z0-9_] name
  int64_t clips = 0;
};

struct ClipDatasetIndex {
  static constexpr uint64_t kMaxIndexBytes = uint64_t(64) << 20;

  SkeletonKind skeleton = SkeletonKind::kTedExpressive;
  MeanDirVecSource mean_source = MeanDirVecSource::kOfficial;
  std::vector<float> mean_dir_vec;        // bones × 3, what dir_vec has subtracted
  std::vector<std::string> speakers;      // speaker id = position
  std::vector<std::string> sources;       // takes the clips came from; source id = position
  std::vector<ClipShardInfo> shards;      // in file order
  nlohmann::ordered_json provenance = nlohmann::ordered_json::object();

  const SkeletonSpec& spec() const { return skeleton_spec(skeleton); }
  int64_t clip_count() const;
  std::map<std::string, int64_t> split_counts() const;
};

// One shard in memory, arrays row-major.
struct ClipShard {
  int64_t clips = 0;
  std::vector<float> dir_vec;         // clips × 34 × D, unit minus mean_dir_vec
  std::vector<float> real;            // clips × 34 × D, child − parent
  std::vector<float> audio;           // clips × 36267, 16 kHz
  std::vector<int64_t> speaker;       // clips, into ClipDatasetIndex::speakers
  std::vector<int64_t> source;        // clips, into ClipDatasetIndex::sources
  std::vector<int64_t> start_frame;   // clips, 15 fps frame of the clip in its source
};

// Split names are [a-z0-9_]{1,32}.
bool is_valid_split_name(const std::string& name);

nlohmann::ordered_json encode_clip_dataset_index(const ClipDatasetIndex& index);
// `label` names the source in errors.
ClipDatasetIndex parse_clip_dataset_index(const nlohmann::json& doc, const std::string& label);
ClipDatasetIndex read_clip_dataset_index(const std::string& dir);

// Shard `shard` of the index: shapes, counts, ids and finiteness checked.
ClipShard read_clip_shard(const std::string& dir, const ClipDatasetIndex& index, size_t shard);
// The same checks on a shard file already open, as the index's shard `shard`
// (which must exist).
ClipShard decode_clip_shard(const SafetensorsFile& file, const ClipDatasetIndex& index, size_t shard);
// Reads every shard; throws on the first problem.
void verify_clip_dataset(const std::string& dir);

}  // namespace c2g2
