// c2g2 eval: FGD, BC and Diversity of a model pack on a clip dataset split,
// next to the ground truth, the VQ-VAE reconstruction and three baselines,
// and optionally the model streamed at given look-aheads.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "core/limits.h"
#include "evaluation/model_evaluation.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "progress_bar.h"
#include "sampler/precision_setting.h"
#include "shared_options.h"

namespace c2g2::cli {
namespace {

struct EvalArgs {
  std::string model, fgd, data, json, split = "test", sampler = "ddim";
  int64_t steps = 50, max_clips = 0, seeds = 1;
  std::vector<double> stream_lookaheads;
  int64_t stream_hop = 0, stream_steps = 0;
  std::optional<double> guidance;
  double eta = 0.0;
  uint64_t seed = 10;
  int threads = 0;
  std::string precision;
  bool quiet = false;
};

void run_eval(const EvalArgs& a) {
  if (!a.json.empty()) check_output_location(a.json);  // before the sampling, not after
  EvaluationOptions options;
  options.split = a.split;
  options.max_clips = a.max_clips;
  options.generation.sampler = a.sampler == "ddim" ? SamplerKind::kDdim : SamplerKind::kDdpm;
  options.generation.steps = a.steps;
  options.generation.guidance_scale = a.guidance;
  options.generation.ddim_eta = a.eta;
  options.generation.seed = a.seed;
  options.generation.threads = a.threads;
  options.generation.precision = parse_precision(a.precision, "--precision");
  options.seed = a.seed;
  options.seed_count = a.seeds;
  options.stream_lookaheads = a.stream_lookaheads;
  options.stream_hop_frames = a.stream_hop;
  options.stream_steps = a.stream_steps;
  ProgressBar bar("sampling", !a.quiet);
  options.progress = [&bar](int64_t done, int64_t total) { bar.update(done, total); };
  const EvaluationReport report = evaluate_model(a.model, a.fgd, a.data, options);
  bar.finish();
  std::fputs(format_evaluation_table(report).c_str(), stdout);
  if (!a.json.empty()) write_file_atomic(a.json, evaluation_json(report).dump(2) + "\n");
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Measure FGD, BC and Diversity of a model pack on a dataset split");
  auto a = std::make_shared<EvalArgs>();
  cmd->add_option("--model", a->model, "Model pack directory")->required();
  cmd->add_option("--fgd", a->fgd, "FGD network directory (c2g2 train fgd, or converted official weights)")
      ->required();
  cmd->add_option("--data", a->data, "Clip dataset directory")->required();
  cmd->add_option("--split", a->split, "Split to evaluate (default test)");
  cmd->add_option("--sampler", a->sampler, "ddim (default) or ddpm")->check(CLI::IsMember({"ddpm", "ddim"}));
  cmd->add_option("--steps", a->steps, "Reverse steps (default 50)")->check(CLI::Range(int64_t(1), int64_t(100000)));
  cmd->add_option("--guidance", a->guidance, "Classifier-free guidance scale (default: the model's)")
      ->check(CLI::Range(0.0, kMaxGuidanceScale));
  cmd->add_option("--eta", a->eta, "DDIM eta: 0 deterministic (default) .. 1 DDPM-like")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seed", a->seed, "Seed of the sampler and of the baselines' random choices");
  cmd->add_option("--seeds", a->seeds, "Evaluate at N seeds from --seed on and report their mean and each seed's line")
      ->check(CLI::Range(int64_t(1), kMaxEvaluationSeeds));
  cmd->add_option("--max-clips", a->max_clips, "Evaluate only the first N clips")
      ->check(CLI::Range(int64_t(2), int64_t(1) << 40));
  // The stream plan checks these again against the model (the steps against
  // its schedule) before anything is sampled.
  auto* lookahead = cmd->add_option("--stream-lookahead", a->stream_lookaheads,
                                    "Also stream each clip at these look-aheads in seconds, comma-separated (e.g. 0,0.5): "
                                    "a row 'model, streamed, look-ahead S s' each")
                        ->delimiter(',')
                        ->check(CLI::Number)
                        ->check(CLI::Range(0.0, kMaxStreamLookaheadSeconds));
  cmd->add_option("--stream-hop", a->stream_hop, "Frames per stream hop, 1 .. 30 (default 2)")
      ->check(CLI::Range(int64_t(1), kMaxStreamHopFrames))
      ->needs(lookahead);
  cmd->add_option("--stream-steps", a->stream_steps, "DDIM steps per stream hop (default 10)")
      ->check(CLI::Range(int64_t(1), kMaxSamplerSteps))
      ->needs(lookahead);
  cmd->add_option("--json", a->json, "Also write the report as JSON");
  add_precision_option(*cmd, a->precision);
  cmd->add_option("--threads", a->threads, "Compute threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a] { run_eval(*a); });
}

}  // namespace c2g2::cli
