// c2g2 train vqvae|ldm|srd|fgd: one training stage from a clip dataset and a
// recipe. Ctrl-C writes a checkpoint; running the same command again resumes.
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "core/error.h"
#include "progress_bar.h"
#include "training/train_model.h"

namespace c2g2::cli {
namespace {

struct TrainArgs {
  std::string stage, data, recipe, out, from;
  int threads = 0;
  int64_t stop_after = 0;
  bool restart = false, quiet = false;
};

std::atomic<int> g_interrupted{0};
extern "C" void on_interrupt(int) { g_interrupted.store(1); }

void run_train(const TrainArgs& a) {
  TrainRequest request;
  request.stage = *find_training_stage(a.stage);
  request.data_dir = a.data;
  request.recipe_path = a.recipe;
  request.out_dir = a.out;
  request.from_pack = a.from;
  request.threads = a.threads;
  request.run.resume = !a.restart;
  request.run.stop_after_steps = a.stop_after;
  request.run.cancel = &g_interrupted;
  ProgressBar bar("training " + a.stage, !a.quiet);
  request.run.progress = [&bar](const TrainingProgress& p) {
    char note[64];
    std::snprintf(note, sizeof note, "loss %.5f", p.loss);
    bar.update(p.step, p.total_steps, note);
  };
  std::signal(SIGINT, on_interrupt);
  const TrainOutcome outcome = train_stage(request);
  std::signal(SIGINT, SIG_DFL);
  bar.finish();
  if (a.quiet) return;
  const TrainingRunReport& r = outcome.run;
  if (r.resumed) std::fprintf(stderr, "c2g2: resumed from step %lld\n", static_cast<long long>(r.resumed_from_step));
  if (!outcome.result_written) {
    std::fprintf(stderr, "c2g2: stopped at step %lld of %lld; run the same command to resume\n",
                 static_cast<long long>(r.steps_done), static_cast<long long>(r.total_steps));
    return;
  }
  std::fprintf(stderr, "c2g2: trained %s for %lld steps in %.1f s: loss %.5f", a.stage.c_str(),
               static_cast<long long>(r.total_steps), r.seconds, r.final_loss);
  if (r.validation_loss >= 0.0) std::fprintf(stderr, ", validation %.5f", r.validation_loss);
  std::fprintf(stderr, "; wrote %s (log in %s)\n", a.out.c_str(), outcome.work_dir.c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train one C2G2 stage (vqvae, ldm, srd) or the FGD network (fgd)");
  auto a = std::make_shared<TrainArgs>();
  cmd->add_option("stage", a->stage, "vqvae, ldm, srd or fgd")->required()->check(
      CLI::IsMember({"vqvae", "ldm", "srd", "fgd"}));
  cmd->add_option("--data", a->data, "Clip dataset directory (dataset.json + shards)")->required();
  cmd->add_option("--recipe", a->recipe, "Training recipe (.json; see recipes/)")->required();
  cmd->add_option("--out", a->out, "Output directory: the model pack (or FGD network) and training/")->required();
  cmd->add_option("--from", a->from, "ldm, srd: the pack with the trained VQ-VAE to start from");
  cmd->add_option("--threads", a->threads, "Compute threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--stop-after", a->stop_after, "Stop with a checkpoint after this many steps (resume later)")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 40));
  cmd->add_flag("--restart", a->restart, "Ignore an existing checkpoint and start from step 0");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar or summary");
  cmd->callback([a] { run_train(*a); });
}

}  // namespace c2g2::cli
