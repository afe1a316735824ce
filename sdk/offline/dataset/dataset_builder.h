// Builds a clip dataset from takes: each a motion (a real-length 15 fps
// motion file, or a mocap file imported with a joint map) with its speech
// audio and speaker. The steps are those of the official cache builder
// (reference spec §2.4); docs/formats/clip_dataset.md describes the result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "audio/speech_audio.h"
#include "dataset/clip_dataset.h"
#include "dataset/clip_dataset_writer.h"
#include "dataset/clip_sampler.h"
#include "dataset/mean_dir_vec.h"

namespace c2g2 {

struct DatasetTake {
  std::string motion_path;     // .json / .c2m motion, or .bvh / .npz mocap
  std::string joint_map_path;  // mocap only; must be empty for a motion file
  std::string audio_path;      // anything load_speech reads
  std::string speaker;
  std::string split;           // empty: default_split of the take's position
};

struct DatasetBuildOptions {
  MeanDirVecSource mean_source = MeanDirVecSource::kOfficial;
  // With kComputed: empty computes the mean from the kept clips; set, it is
  // another dataset's computed mean (bones × 3 values, e.g. a model pack's),
  // so that the clips live in that model's space and can train it further.
  std::vector<float> computed_mean;
  int64_t clips_per_shard = ClipDatasetWriter::kDefaultClipsPerShard;
  AudioLoadOptions audio;
};

struct DatasetBuildReport {
  ClipDatasetIndex index;
  ClipSamplingStats stats;  // over all takes
};

// The official rule (spec §2.5) applied to takes, the unit it splits: of
// every ten, the 9th goes to "val", the 10th to "test", the rest to
// "train". Splitting the overlapping windows instead would put nearly the
// same frames in two splits.
std::string default_split(size_t take_index);

// All takes must import to one skeleton. With kComputed and no
// computed_mean the mean is taken over the kept clips (all splits) before
// anything is written; a computed_mean that does not fit the skeleton is
// refused (check_mean_dir_vec) before anything is written.
DatasetBuildReport build_clip_dataset(const std::vector<DatasetTake>& takes, const std::string& dir,
                                      const DatasetBuildOptions& options = {});

}  // namespace c2g2
