// A training clip dataset (docs/formats/clip_dataset.md) made from a freshly
// generated synthetic corpus: every take is written as a take folder
// (take_writer.h) and then cut into clips by build_clip_dataset with the mean
// computed from the data, or a given one. Takes are generated one at a time,
// so memory holds one take's speech plus the motions the dataset builder
// keeps (~0.5 KB per frame), not the corpus.
//
// Splits are the builder's default, by position in the take list: of every
// ten takes the 9th goes to val, the 10th to test. Takes are listed
// speaker-major (all of speaker 0 first), and any ten consecutive positions
// contain one of each, so with takes_per_speaker ≥ 10 every speaker has val
// and test takes; with fewer, only some speakers do.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dataset/clip_dataset_writer.h"
#include "dataset/dataset_builder.h"
#include "synthetic/corpus_generator.h"

namespace c2g2 {

struct SyntheticDatasetOptions {
  CorpusOptions corpus;
  std::string takes_dir;  // where the take folders go; empty: <dataset_dir>/takes
  int64_t clips_per_shard = ClipDatasetWriter::kDefaultClipsPerShard;
  // Empty: the mean pose is computed from the kept clips. Set: these
  // ted_expressive values are subtracted instead (a model pack's mean, so a
  // larger corpus lives in that model's space and can train its later
  // stages); `mean_dir_vec_from` says where they came from, for the
  // provenance.
  std::vector<float> mean_dir_vec;
  std::string mean_dir_vec_from;
  // Called after each take is written with (takes written, takes in all),
  // e.g. for a progress bar. Cutting the clips follows the last call and
  // takes about a fifth of the time.
  std::function<void(int64_t done, int64_t total)> progress;
};

// `dataset_dir` must be absent or empty and a given mean must fit the
// skeleton (kInvalidArgument, both checked before anything is generated). The corpus options and the takes folder are
// recorded in the dataset's provenance under "synthetic_corpus". The speech
// (and so the motion) is reproducible from a fresh process only, as
// docs/synthetic_corpus.md explains. Returns what build_clip_dataset reports,
// with that provenance.
DatasetBuildReport build_synthetic_dataset(const SyntheticDatasetOptions& options, const std::string& dataset_dir);

}  // namespace c2g2
