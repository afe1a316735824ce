// `c2g2 eval`: the paper's Table 1 measured on one split of a clip dataset —
// FGD, BC and Diversity for the ground truth, the VQ-VAE's reconstruction,
// the model, and three baselines (the mean pose, a random real clip, the model
// given another clip's audio) — plus the speaker decoder's bone-length error.
// Sampler seeds move FGD by more than the gaps between candidate models, so a
// run can repeat at several seeds and report their mean. Torch-free interface.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sampler/generation_options.h"

namespace c2g2 {

constexpr int64_t kMaxEvaluationSeeds = 64;
constexpr size_t kMaxEvaluationStreamLookaheads = 16;

struct EvaluationOptions {
  std::string split = "test";
  // How the model samples each clip's window: the ground truth's first four
  // frames seed it and the clip's audio conditions it (spec §9.1).
  GenerationOptions generation;
  uint64_t seed = 10;             // baselines' random choices and the Diversity pairs
  // Runs at seed, seed + 1, ...: each sets the sampler's seed (generation.seed
  // + k) and the baselines' (seed + k).
  int64_t seed_count = 1;
  int64_t max_clips = 0;          // 0: every clip of the split
  int64_t diversity_batch = 32;   // batch of the official Diversity's batch shuffle
  // A row "model, streamed, look-ahead X s" per look-ahead (seconds): each
  // clip's audio fed to a live stream (stream/gesture_stream.h) in 20 ms
  // chunks, starting from the same ground-truth frames as the model row, and
  // scored as that row. Empty (the default): no streamed rows.
  std::vector<double> stream_lookaheads;
  // The streams' frames per hop and DDIM steps per hop; 0 = the stream's
  // defaults. Their seed is the run's sampler seed; guidance, eta and
  // kernels are the model row's. They compute on one thread, as a game's
  // streams do (a second thread slows a hop down, docs/streaming.md).
  int64_t stream_hop_frames = 0;
  int64_t stream_steps = 0;
  std::function<void(int64_t done, int64_t total)> progress;  // sampled clips, over every run
};

struct ConditionScores {
  std::string name;
  double fgd = 0.0;
  double bc_per_frame = 0.0;  // NaN when no clip had a motion beat
  double bc_per_bone = 0.0;
  // Per-frame variant, each clip's motion scored against another clip's audio
  // (the pairing the shuffled-audio row is conditioned on): what BC gives
  // this motion whatever the speech, so BC frame minus this is what the
  // row's own audio adds. NaN when no clip had a motion beat.
  double bc_per_frame_other_audio = 0.0;
  double diversity_official = 0.0;
  double diversity_paper = 0.0;
  int64_t bc_scored_clips = 0;  // per-frame variant
  // Per-frame variant: BC rises with the number of motion beats alone (a
  // jittery motion scores high against any audio), so read it beside this.
  double motion_beats_per_clip = 0.0;
};

// The table at one seed.
struct EvaluationRun {
  uint64_t seed = 0;  // the sampler's
  std::vector<ConditionScores> conditions;  // ground truth first
  // Speaker decoder with each clip's frame-0 reference: |length − reference| /
  // reference over every bone and frame; negative without a speaker decoder.
  double bone_length_error_mean = -1.0, bone_length_error_max = -1.0;
  // With the pack's bone-length bound: the fraction of bone lengths it moved.
  double bone_lengths_bounded = 0.0;

  const ConditionScores& condition(const std::string& name) const;
};

// One streamed row's settings, as the stream plan resolved them.
struct StreamedRow {
  std::string name;  // "model, streamed, look-ahead 0.5 s"
  double lookahead_seconds = 0.0;
  // From a frame's first sample to the hop that computes it, compute aside
  // (StreamPlan::latency_seconds: at least the hop).
  double latency_seconds = 0.0;
};

struct EvaluationReport {
  std::string model_name, fgd_network, split;
  int64_t clips = 0;
  std::string sampler;  // "ddim-50", ...
  double guidance_scale = 0.0;
  double max_bone_length_ratio = 0.0;  // the pack's bound; 0: none
  // The streamed rows (their scores are conditions of the runs, after the others).
  std::vector<StreamedRow> streamed;
  std::string stream_sampler;  // "ddim-10"; empty without streamed rows
  int64_t stream_hop_frames = 0;
  std::vector<EvaluationRun> runs;  // one per seed
  // The runs' mean: every score averaged (bc_scored_clips rounded down), the
  // bone error's mean and bounded fraction averaged and its max the largest;
  // seed = the first's.
  EvaluationRun mean;
  double seconds = 0.0;

  const ConditionScores& condition(const std::string& name) const { return mean.condition(name); }
};

EvaluationReport evaluate_model(const std::string& pack_dir, const std::string& fgd_dir, const std::string& data_dir,
                                const EvaluationOptions& options);

// The mean table; with streamed rows a line each with its FGD's ratio to the
// model's; with several runs also a line per seed with the model's FGD (and
// its ratio to the mean pose's), BC and bone error.
std::string format_evaluation_table(const EvaluationReport& report);
// The mean at the top level (as a one-seed report reads); with several runs
// also "seeds" and each run's table under "runs".
nlohmann::ordered_json evaluation_json(const EvaluationReport& report);

}  // namespace c2g2
