// Writes a clip dataset (clip_dataset.h) one clip at a time: clips collect
// per split and go to a shard each time a split reaches the clip budget;
// dataset.json is written last, so a directory without it is an unfinished
// build. Every file is written atomically.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dataset/clip_dataset.h"
#include "dataset/clip_sampler.h"

namespace c2g2 {

class ClipDatasetWriter {
 public:
  static constexpr int64_t kDefaultClipsPerShard = 512;  // about 80 MB of TED Expressive clips

  // `dir` must be absent or empty (kInvalidArgument otherwise): shards of an
  // older dataset must never mix into a new one. `mean_dir_vec` is bones × 3.
  ClipDatasetWriter(std::string dir, SkeletonKind skeleton, MeanDirVecSource mean_source,
                    std::vector<float> mean_dir_vec, int64_t clips_per_shard = kDefaultClipsPerShard);

  // Ids for names, the same id for a name seen before.
  int64_t speaker_id(const std::string& name);
  int64_t source_id(const std::string& file);
  // dir_vec is derived from the clip's real-length vectors: normalised to
  // unit length, minus the dataset's mean_dir_vec.
  void add(const std::string& split, const SampledClip& clip, int64_t speaker, int64_t source);
  // Writes the remaining shards and dataset.json; returns the index written.
  ClipDatasetIndex finish(nlohmann::ordered_json provenance);

 private:
  void flush(const std::string& split);

  std::string dir_;
  ClipDatasetIndex index_;
  int64_t clips_per_shard_;
  std::map<std::string, ClipShard> pending_;
  bool finished_ = false;
};

}  // namespace c2g2
