// c2g2 corpus: generate the synthetic co-speech corpus (espeak-ng speech with
// procedural gestures) and cut it into a training clip dataset.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "io/model_pack_manifest.h"
#include "progress_bar.h"
#include "synthetic/synthetic_dataset.h"

namespace c2g2::cli {
namespace {

struct CorpusArgs {
  std::string out, takes_dir, mean_from;
  CorpusOptions corpus;
  bool quiet = false;
};

void run_corpus(const CorpusArgs& a) {
  SyntheticDatasetOptions options;
  options.corpus = a.corpus;
  options.takes_dir = a.takes_dir;
  if (!a.mean_from.empty()) {
    const ModelPackManifest pack = read_model_pack_manifest(a.mean_from);
    options.mean_dir_vec = pack.mean_dir_vec;
    options.mean_dir_vec_from = model_pack_paths(a.mean_from).manifest;
  }
  ProgressBar bar("synthesising takes", !a.quiet);
  options.progress = [&bar](int64_t done, int64_t total) { bar.update(done, total); };
  const DatasetBuildReport report = build_synthetic_dataset(options, a.out);
  bar.finish();
  if (a.quiet) return;
  std::fprintf(stderr, "c2g2: wrote %s: %lld clips", a.out.c_str(), static_cast<long long>(report.index.clip_count()));
  for (const auto& [split, clips] : report.index.split_counts())
    std::fprintf(stderr, ", %s %lld", split.c_str(), static_cast<long long>(clips));
  std::fprintf(stderr, " (%zu speakers)\n", report.index.speakers.size());
}

}  // namespace

void add_corpus_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("corpus", "Make a synthetic training dataset: espeak-ng speech, procedural gestures");
  auto a = std::make_shared<CorpusArgs>();
  cmd->add_option("--out", a->out, "Dataset directory to create (must not exist or be empty)")->required();
  cmd->add_option("--takes-dir", a->takes_dir, "Where the take folders go (default: <out>/takes)");
  cmd->add_option("--seed", a->corpus.seed, "Corpus seed (texts, speakers, gestures)");
  cmd->add_option("--speakers", a->corpus.speakers, "Invented speakers")->check(CLI::Range(1, 64));
  cmd->add_option("--takes", a->corpus.takes_per_speaker, "Takes per speaker")->check(CLI::Range(1, 10000));
  cmd->add_option("--min-sentences", a->corpus.min_sentences, "Sentences per take, at least")->check(CLI::Range(1, 100));
  cmd->add_option("--max-sentences", a->corpus.max_sentences, "Sentences per take, at most")->check(CLI::Range(1, 100));
  cmd->add_option("--mean-from", a->mean_from,
                  "Subtract this model pack's mean pose instead of computing one, so the clips can train its "
                  "later stages (e.g. a larger corpus for the diffusion stage)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar or summary");
  cmd->callback([a] { run_corpus(*a); });
}

}  // namespace c2g2::cli
