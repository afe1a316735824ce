#include "synthetic/synthetic_dataset.h"

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "dataset/mean_dir_vec.h"
#include "io/atomic_file.h"
#include "motion/skeleton.h"
#include "synthetic/take_writer.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

// The clip dataset writer wants an empty directory, but the takes usually
// live inside the dataset directory; the clips are built here first and
// moved up (a rename within the same directory tree).
constexpr const char* kStagingDir = ".clips-partial";

nlohmann::ordered_json corpus_provenance(const SyntheticDatasetOptions& options, const std::string& takes_dir) {
  const CorpusOptions& o = options.corpus;
  const std::string mean = options.mean_dir_vec.empty() ? "computed from these clips"
                           : options.mean_dir_vec_from.empty() ? "given"
                                                               : "given, from " + options.mean_dir_vec_from;
  return {{"generator", "c2g2 build_synthetic_dataset"},
          {"note", "procedural stand-in for motion capture; not real human motion"},
          {"seed", o.seed},
          {"speakers", o.speakers},
          {"takes_per_speaker", o.takes_per_speaker},
          {"min_sentences", o.min_sentences},
          {"max_sentences", o.max_sentences},
          {"min_gap_s", o.min_gap_s},
          {"max_gap_s", o.max_gap_s},
          {"takes_dir", takes_dir},
          {"mean_dir_vec", mean}};
}

void move_file(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) fail(ErrorCode::kIo, "build_synthetic_dataset: cannot move '" + from.string() + "' to '" + to.string() +
                                   "': " + ec.message());
}

}  // namespace

DatasetBuildReport build_synthetic_dataset(const SyntheticDatasetOptions& options, const std::string& dataset_dir) {
  validate_corpus_options(options.corpus);
  if (dataset_dir.empty()) fail(ErrorCode::kInvalidArgument, "build_synthetic_dataset: no dataset directory given");
  std::error_code ec;
  if (fs::exists(dataset_dir, ec) && !fs::is_empty(dataset_dir, ec))
    fail(ErrorCode::kInvalidArgument, dataset_dir + ": the dataset directory exists and is not empty");
  if (!options.mean_dir_vec.empty())
    check_mean_dir_vec(options.mean_dir_vec, skeleton_spec(SkeletonKind::kTedExpressive),
                       options.mean_dir_vec_from.empty() ? dataset_dir : options.mean_dir_vec_from);
  const std::string takes_dir = options.takes_dir.empty() ? dataset_dir + "/takes" : options.takes_dir;

  const std::vector<SyntheticSpeaker> speakers = corpus_speakers(options.corpus);
  const int64_t total = int64_t(speakers.size()) * options.corpus.takes_per_speaker;
  std::vector<DatasetTake> takes;
  takes.reserve(size_t(total));
  for (const SyntheticSpeaker& speaker : speakers)
    for (int t = 0; t < options.corpus.takes_per_speaker; ++t) {
      const SyntheticTake take = generate_take(options.corpus, speaker, t);
      const std::string folder = takes_dir + "/" + take.name;
      write_take_folder(folder, take);
      // Empty split: the builder's default rule by position (see the header).
      takes.push_back({folder + "/motion_real.json", "", folder + "/audio.wav", take.speaker_name, ""});
      if (options.progress) options.progress(int64_t(takes.size()), total);
    }

  DatasetBuildOptions build;
  build.mean_source = MeanDirVecSource::kComputed;
  build.computed_mean = options.mean_dir_vec;
  build.clips_per_shard = options.clips_per_shard;
  const fs::path dir(dataset_dir), staging = dir / kStagingDir;
  DatasetBuildReport report = build_clip_dataset(takes, staging.string(), build);
  for (const ClipShardInfo& shard : report.index.shards) move_file(staging / shard.file, dir / shard.file);
  report.index.provenance["synthetic_corpus"] = corpus_provenance(options, takes_dir);
  // dataset.json last, as the writer does: without it the directory is an unfinished build.
  write_file_atomic((dir / kClipDatasetIndexFile).string(), encode_clip_dataset_index(report.index).dump(1) + "\n");
  // The dataset is complete; an empty staging folder left behind harms nothing.
  fs::remove(staging / kClipDatasetIndexFile, ec);
  fs::remove(staging, ec);
  return report;
}

}  // namespace c2g2
