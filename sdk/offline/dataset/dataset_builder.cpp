#include "dataset/dataset_builder.h"

#include "core/error.h"
#include "mocap/mocap_import.h"
#include "motion/motion_io.h"

namespace c2g2 {
namespace {

bool is_motion_file(const std::string& path) {
  try {
    motion_format_for_path(path);
    return true;
  } catch (const Error&) {
    return false;
  }
}

Motion load_take_motion(const DatasetTake& take) {
  if (is_motion_file(take.motion_path)) {
    if (!take.joint_map_path.empty())
      fail(ErrorCode::kInvalidArgument,
           take.motion_path + ": a joint map is only for mocap files, this is a motion file");
    return read_motion(take.motion_path);
  }
  if (take.joint_map_path.empty())
    fail(ErrorCode::kInvalidArgument, take.motion_path + ": a mocap file needs a joint map");
  MocapImportOptions options;
  options.representation = DirRepresentation::kRealLength;
  return import_mocap(take.motion_path, read_joint_map(take.joint_map_path), options);
}

nlohmann::ordered_json stats_json(const ClipSamplingStats& s) {
  return {{"windows", s.windows},
          {"kept", s.kept},
          {"rejected", {{"words", s.rejected_words},
                        {"pose", s.rejected_pose},
                        {"spine_angle", s.rejected_spine_angle},
                        {"motion", s.rejected_motion}}}};
}

}  // namespace

std::string default_split(size_t take_index) {
  switch (take_index % 10) {
    case 8: return "val";
    case 9: return "test";
    default: return "train";
  }
}

DatasetBuildReport build_clip_dataset(const std::vector<DatasetTake>& takes, const std::string& dir,
                                      const DatasetBuildOptions& options) {
  if (takes.empty()) fail(ErrorCode::kInvalidArgument, dir + ": no takes to build a dataset from");
  // Motions first: they decide the skeleton, the kept windows and a computed
  // mean before any shard is written; audio is loaded one take at a time.
  std::vector<Motion> motions;
  std::vector<std::vector<int64_t>> windows;
  DatasetBuildReport report;
  for (const DatasetTake& take : takes) {
    if (take.speaker.empty()) fail(ErrorCode::kInvalidArgument, take.motion_path + ": the take has no speaker name");
    if (!take.split.empty() && !is_valid_split_name(take.split))
      fail(ErrorCode::kInvalidArgument, take.motion_path + ": split '" + take.split + "' is not [a-z0-9_]{1,32}");
    motions.push_back(load_take_motion(take));
    if (motions.back().skeleton != motions.front().skeleton)
      fail(ErrorCode::kInvalidArgument, take.motion_path + ": skeleton " + motions.back().spec().name +
                                            " differs from the first take's " + motions.front().spec().name);
    windows.push_back(select_windows(motions.back(), nullptr, take.motion_path, report.stats));
  }
  const SkeletonSpec& spec = motions.front().spec();
  std::vector<float> mean = spec.mean_dir_vec;
  if (options.mean_source == MeanDirVecSource::kComputed && !options.computed_mean.empty()) {
    check_mean_dir_vec(options.computed_mean, spec, dir);
    mean = options.computed_mean;
  } else if (options.mean_source == MeanDirVecSource::kComputed) {
    MeanDirVecAccumulator accumulator(spec);
    for (size_t t = 0; t < takes.size(); ++t)
      for (int64_t start : windows[t])
        accumulator.add_real(motions[t].dirs.data() + size_t(start) * size_t(spec.dir_vec_width()), kWindowFrames);
    mean = accumulator.mean();
  }

  ClipDatasetWriter writer(dir, spec.kind, options.mean_source, mean, options.clips_per_shard);
  for (size_t t = 0; t < takes.size(); ++t) {
    const DatasetTake& take = takes[t];
    const std::string split = take.split.empty() ? default_split(t) : take.split;
    const int64_t speaker = writer.speaker_id(take.speaker);
    const int64_t source = writer.source_id(take.motion_path);
    if (windows[t].empty()) continue;
    const Waveform audio = load_speech(take.audio_path, options.audio).waveform;
    for (int64_t start : windows[t]) writer.add(split, cut_clip(motions[t], audio, start, take.motion_path), speaker, source);
  }
  nlohmann::ordered_json provenance = {{"builder", "c2g2 build_clip_dataset"},
                                       {"split_rule", "per take: index % 10 == 8 -> val, 9 -> test, else train "
                                                      "(unless the take names its split)"},
                                       {"sampling", stats_json(report.stats)}};
  report.index = writer.finish(std::move(provenance));
  return report;
}

}  // namespace c2g2
