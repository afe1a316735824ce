#include "evaluation/model_evaluation.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "audio/waveform.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/seed_mix.h"
#include "engine/gesture_engine.h"
#include "evaluation/streamed_clips.h"
#include "metrics/beat_consistency.h"
#include "metrics/diversity.h"
#include "metrics/frechet_distance.h"
#include "model/bone_length_bound.h"
#include "model/fgd_network.h"
#include "model/model_pack.h"
#include "sampler/window_sampler.h"
#include "stream/stream_plan.h"
#include "synthetic/random.h"
#include "training/trained_pack.h"
#include "training/training_clips.h"

namespace c2g2 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Inputs {
  std::shared_ptr<model::ModelPack> pack;
  std::shared_ptr<const GestureModel> model;  // the pack, for the streamed rows
  std::shared_ptr<model::FgdNetwork> fgd;
  ClipDatasetIndex index;
  TrainingClips clips;
  torch::Tensor mean;  // D
  // Each clip's audio onsets (BC's audio side): the same for every row, so
  // found once.
  std::vector<std::vector<double>> onsets;
};

Inputs load_inputs(const std::string& pack_dir, const std::string& fgd_dir, const std::string& data_dir,
                   const EvaluationOptions& o) {
  Inputs in;
  in.pack = model::load_model_pack(pack_dir);
  require_trained_diffusion(in.pack->manifest, pack_dir);
  in.model = std::make_shared<const GestureModel>(in.pack);
  in.fgd = model::load_fgd_network(fgd_dir);
  in.index = read_clip_dataset_index(data_dir);
  if (in.pack->manifest.skeleton != in.index.spec().name || in.fgd->manifest.skeleton != in.index.spec().name)
    fail(ErrorCode::kInvalidArgument, "eval: the pack (" + in.pack->manifest.skeleton + "), the FGD network (" +
                                          in.fgd->manifest.skeleton + ") and the dataset (" + in.index.spec().name +
                                          ") must share one skeleton");
  require_same_mean_pose(in.pack->manifest.mean_dir_vec, in.index.mean_dir_vec, pack_dir + " and " + data_dir);
  require_same_mean_pose(in.fgd->manifest.mean_dir_vec, in.index.mean_dir_vec, fgd_dir + " and " + data_dir);
  in.clips = load_training_clips(data_dir, in.index, o.split, true);
  if (o.max_clips > 0 && o.max_clips < in.clips.size()) in.clips = in.clips.slice(0, o.max_clips);
  if (in.clips.size() < 2) fail(ErrorCode::kInvalidArgument, data_dir + ": eval needs at least 2 clips in '" + o.split + "'");
  in.mean = torch::tensor(in.index.mean_dir_vec);
  const audio::OnsetSettings settings =
      audio::librosa_onset_settings(metrics::official_bc_options(in.index.skeleton).librosa, kSpeechSampleRate);
  const torch::Tensor audio = in.clips.audio.contiguous();
  for (int64_t i = 0; i < audio.size(0); ++i)
    in.onsets.push_back(audio::onset_times(audio[i].data_ptr<float>(), audio.size(1), settings));
  return in;
}

// i → another clip, at a random offset, so no clip keeps its own partner.
std::vector<int64_t> shifted_partners(int64_t n, uint64_t seed) {
  SyntheticRng rng(seed);
  const int64_t offset = 1 + static_cast<int64_t>(rng.index(static_cast<size_t>(n - 1)));
  std::vector<int64_t> p(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) p[static_cast<size_t>(i)] = (i + offset) % n;
  return p;
}

std::vector<int64_t> random_partners(int64_t n, uint64_t seed) {
  SyntheticRng rng(seed);
  std::vector<int64_t> p(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    int64_t j = static_cast<int64_t>(rng.index(static_cast<size_t>(n - 1)));
    p[static_cast<size_t>(i)] = j >= i ? j + 1 : j;
  }
  return p;
}

// Each clip's motion beat times.
std::vector<std::vector<double>> motion_beat_times(const Inputs& in, const torch::Tensor& unit,
                                                   metrics::BcNormalization normalization) {
  const torch::Tensor u = unit.contiguous();
  std::vector<std::vector<double>> beats;
  for (int64_t i = 0; i < u.size(0); ++i)
    beats.push_back(metrics::motion_beats(in.index.skeleton, u[i].data_ptr<float>(), u.size(1), normalization).times);
  return beats;
}

// Clip i's beats against the onsets of clip audio_of[i].
double beat_consistency(const Inputs& in, const std::vector<std::vector<double>>& beats,
                        const std::vector<int64_t>& audio_of, int64_t* scored, double* beats_per_clip) {
  metrics::BeatConsistency bc(metrics::official_bc_options(in.index.skeleton));
  for (size_t i = 0; i < beats.size(); ++i) bc.add_times(beats[i], in.onsets[static_cast<size_t>(audio_of[i])]);
  if (scored) *scored = bc.scored_samples();
  if (beats_per_clip)
    *beats_per_clip = static_cast<double>(bc.motion_beat_count()) / static_cast<double>(bc.samples_added());
  return bc.scored_samples() > 0 ? bc.value() : kNaN;
}

// `own` maps every clip to itself, `other` to the shuffled-audio row's partner.
ConditionScores score(const Inputs& in, const std::string& name, const torch::Tensor& model_space,
                      const torch::Tensor& real_features, const std::vector<int64_t>& own,
                      const std::vector<int64_t>& other, const EvaluationOptions& o) {
  ConditionScores s;
  s.name = name;
  const torch::Tensor features = in.fgd->features(model_space).contiguous();
  const int64_t n = features.size(0), f = features.size(1);
  s.fgd = metrics::frechet_distance(features.data_ptr<float>(), n, real_features.data_ptr<float>(), n, f);
  const torch::Tensor unit = model_space + in.mean.view({1, 1, -1});
  const auto frame_beats = motion_beat_times(in, unit, metrics::BcNormalization::kPerFrame);
  s.bc_per_frame = beat_consistency(in, frame_beats, own, &s.bc_scored_clips, &s.motion_beats_per_clip);
  s.bc_per_frame_other_audio = beat_consistency(in, frame_beats, other, nullptr, nullptr);
  s.bc_per_bone = beat_consistency(in, motion_beat_times(in, unit, metrics::BcNormalization::kPerBone), own, nullptr,
                                   nullptr);
  s.diversity_official =
      metrics::official_diversity(features.data_ptr<float>(), n, f, std::min(o.diversity_batch, n), o.seed);
  s.diversity_paper =
      metrics::paper_diversity(features.data_ptr<float>(), n, f, o.seed, std::min(metrics::kPaperDiversityPairs, n / 2));
  return s;
}

struct Sampled {
  torch::Tensor model_space;  // N × 34 × D
  std::vector<double> bone_errors;
  int64_t bounded_bones = 0;  // lengths on the pack's bound
};

// One window per clip: seeded by the ground truth's first frames, conditioned
// on the audio of clip audio_of[i]. With `reference` the speaker decoder's
// bone lengths are compared with each clip's frame-0 reference.
Sampled sample_clips(const Inputs& in, const std::vector<int64_t>& audio_of, const EvaluationOptions& o,
                     const GenerationPlan& plan, bool measure_bones, int64_t progress_base, int64_t progress_total) {
  torch::NoGradGuard no_grad;
  const auto& d = in.pack->dims;
  const int64_t n = in.clips.size();
  const sampler::SamplerRun run(*in.pack, plan);
  std::vector<torch::Tensor> out;
  Sampled s;
  for (int64_t i = 0; i < n; ++i) {
    model::SeededNoise noise(mix_seed(plan.seed, static_cast<uint64_t>(i)));
    const torch::Tensor wav = in.clips.audio[audio_of[static_cast<size_t>(i)]].unsqueeze(0);
    const torch::Tensor seed = in.clips.dir_vec[i].slice(0, 0, d.seed_frames);
    sampler::WindowResult r = sampler::sample_window(run, wav, seed, noise);
    out.push_back(r.dir_vec[0]);
    if (measure_bones) {
      const torch::Tensor reference = in.clips.real[i][0].unsqueeze(0);
      const torch::Tensor real = sampler::speaker_decode(*in.pack, r.latent, reference, plan.as_run, noise);
      const torch::Tensor lengths = real.view({d.frames, -1, 3}).norm(2, -1);
      const torch::Tensor ref = reference.view({-1, 3}).norm(2, -1).clamp_min(1e-6);
      const torch::Tensor ratio = (lengths / ref.unsqueeze(0)).contiguous();
      const double bound = in.pack->manifest.srd_max_bone_length_ratio;
      for (const float* x = ratio.data_ptr<float>(); x != ratio.data_ptr<float>() + ratio.numel(); ++x) {
        s.bone_errors.push_back(std::abs(*x - 1.0));
        if (bound > 0.0 && model::on_bone_length_bound(*x, bound)) ++s.bounded_bones;
      }
    }
    if (o.progress) o.progress(progress_base + i + 1, progress_total);
  }
  s.model_space = torch::stack(out);
  return s;
}

std::string sampler_label(const GenerationPlan& g) {
  const std::string steps = std::to_string(g.steps);
  if (g.sampler == SamplerKind::kDdpm) return "ddpm-" + steps;
  if (g.ddim_eta == 0.0) return "ddim-" + steps;
  char eta[32];
  std::snprintf(eta, sizeof eta, "%g", g.ddim_eta);
  return "ddim-" + steps + "-eta" + eta;
}

struct StreamedRowPlan {
  std::string name;
  StreamOptions options;  // checked by plan_stream; the seed is set per clip
};

// The streamed rows' stream options, each checked by the stream plan before
// anything is sampled; `report` gets their settings.
std::vector<StreamedRowPlan> plan_streamed_rows(const ModelPackManifest& manifest, const EvaluationOptions& o,
                                                EvaluationReport& report) {
  if (o.stream_lookaheads.size() > kMaxEvaluationStreamLookaheads)
    fail(ErrorCode::kInvalidArgument, "eval: at most " + std::to_string(kMaxEvaluationStreamLookaheads) +
                                          " stream look-aheads, not " + std::to_string(o.stream_lookaheads.size()));
  std::vector<StreamedRowPlan> rows;
  for (const double lookahead : o.stream_lookaheads) {
    StreamedRowPlan row;
    row.name = "model, streamed, look-ahead " + short_number(lookahead) + " s";
    for (const auto& earlier : rows)
      if (earlier.name == row.name)
        fail(ErrorCode::kInvalidArgument, "eval: stream look-ahead " + short_number(lookahead) + " s is given twice");
    StreamOptions& s = row.options;
    s.lookahead_seconds = lookahead;
    s.hop_frames = o.stream_hop_frames;
    s.steps = o.stream_steps;
    s.ddim_eta = o.generation.ddim_eta;
    s.guidance_scale = o.generation.guidance_scale;
    s.fast_kernels = o.generation.fast_kernels;
    s.precision = o.generation.precision;
    StreamPlan plan;
    try {
      plan = plan_stream(manifest, s);
    } catch (const Error& e) {
      fail(e.code(), "eval: the stream at look-ahead " + short_number(lookahead) + " s: " + e.what());
    }
    report.streamed.push_back({row.name, lookahead, plan.latency_seconds()});
    report.stream_sampler = sampler_label(plan.generation);
    report.stream_hop_frames = plan.hop_frames;
    rows.push_back(std::move(row));
  }
  return rows;
}

// The table at one seed: the model sampled twice (own and shuffled audio),
// streamed at each look-ahead, every row scored.
EvaluationRun run_at_seed(const Inputs& in, const torch::Tensor& real_features, const torch::Tensor& reconstruction,
                          const EvaluationOptions& o, const GenerationPlan& plan,
                          const std::vector<StreamedRowPlan>& streamed, int64_t progress_base,
                          int64_t progress_total) {
  const int64_t n = in.clips.size();
  EvaluationRun run;
  run.seed = plan.seed;
  std::vector<int64_t> own(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) own[static_cast<size_t>(i)] = i;
  const std::vector<int64_t> partners = shifted_partners(n, mix_seed(o.seed, 2));
  auto add = [&](const std::string& name, const torch::Tensor& model_space) {
    run.conditions.push_back(score(in, name, model_space, real_features, own, partners, o));
  };
  add("ground truth", in.clips.dir_vec);
  add("vq-vae reconstruction", reconstruction);
  Sampled model = sample_clips(in, own, o, plan, static_cast<bool>(in.pack->srd), progress_base, progress_total);
  add("model", model.model_space);
  add("mean pose", torch::zeros_like(in.clips.dir_vec));
  add("random real clip",
      in.clips.dir_vec.index_select(0, torch::tensor(random_partners(n, mix_seed(o.seed, 1)), torch::kInt64)));
  Sampled shuffled = sample_clips(in, partners, o, plan, false, progress_base + n, progress_total);
  add("model, shuffled audio", shuffled.model_space);
  int64_t done = progress_base + 2 * n;
  for (const auto& row : streamed)
    add(row.name, stream_clips(in.model, in.clips.dir_vec, in.clips.audio, row.options, plan.seed,
                               in.pack->dims.seed_frames, [&] {
                                 if (o.progress) o.progress(++done, progress_total);
                               }));

  if (!model.bone_errors.empty()) {
    double sum = 0.0, worst = 0.0;
    for (double e : model.bone_errors) {
      sum += e;
      worst = std::max(worst, e);
    }
    run.bone_length_error_mean = sum / static_cast<double>(model.bone_errors.size());
    run.bone_length_error_max = worst;
    run.bone_lengths_bounded =
        static_cast<double>(model.bounded_bones) / static_cast<double>(model.bone_errors.size());
  }
  return run;
}

EvaluationRun mean_of_runs(const std::vector<EvaluationRun>& runs) {
  EvaluationRun m = runs.front();
  const double k = static_cast<double>(runs.size());
  for (size_t c = 0; c < m.conditions.size(); ++c) {
    ConditionScores& s = m.conditions[c];
    s.fgd = s.bc_per_frame = s.bc_per_bone = s.bc_per_frame_other_audio = s.diversity_official = s.diversity_paper =
        s.motion_beats_per_clip = 0.0;
    int64_t scored = 0;
    for (const auto& r : runs) {
      const ConditionScores& x = r.conditions[c];
      s.fgd += x.fgd / k;  // NaN in any run stays NaN
      s.bc_per_frame += x.bc_per_frame / k;
      s.bc_per_bone += x.bc_per_bone / k;
      s.bc_per_frame_other_audio += x.bc_per_frame_other_audio / k;
      s.diversity_official += x.diversity_official / k;
      s.diversity_paper += x.diversity_paper / k;
      s.motion_beats_per_clip += x.motion_beats_per_clip / k;
      scored += x.bc_scored_clips;
    }
    s.bc_scored_clips = scored / static_cast<int64_t>(runs.size());
  }
  if (m.bone_length_error_mean >= 0.0) {
    m.bone_length_error_mean = m.bone_lengths_bounded = 0.0;
    for (const auto& r : runs) {
      m.bone_length_error_mean += r.bone_length_error_mean / k;
      m.bone_lengths_bounded += r.bone_lengths_bounded / k;
      m.bone_length_error_max = std::max(m.bone_length_error_max, r.bone_length_error_max);
    }
  }
  return m;
}

// The product target is a streamed FGD within 1.3x of the model's at 0.5 s.
double streamed_fgd_ratio(const EvaluationReport& r, const StreamedRow& row) {
  return r.condition(row.name).fgd / r.condition("model").fgd;
}

}  // namespace

const ConditionScores& EvaluationRun::condition(const std::string& name) const {
  for (const auto& c : conditions)
    if (c.name == name) return c;
  fail(ErrorCode::kInvalidArgument, "evaluation report: no condition '" + name + "'");
}

EvaluationReport evaluate_model(const std::string& pack_dir, const std::string& fgd_dir, const std::string& data_dir,
                                const EvaluationOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  if (o.seed_count < 1 || o.seed_count > kMaxEvaluationSeeds)
    fail(ErrorCode::kInvalidArgument, "eval: the number of seeds must be 1.." + std::to_string(kMaxEvaluationSeeds) +
                                          ", not " + std::to_string(o.seed_count));
  torch::NoGradGuard no_grad;
  check_threads(o.generation.threads);
  torch::set_num_threads(resolved_threads(o.generation.threads));
  Inputs in = load_inputs(pack_dir, fgd_dir, data_dir, o);
  // Each clip is one window, seeded by its own first frames.
  const GenerationPlan plan =
      plan_generation(in.pack->manifest, static_cast<bool>(in.pack->srd), o.generation, in.pack->dims.frames);
  const int64_t n = in.clips.size();
  EvaluationReport report;
  report.model_name = in.pack->manifest.name;
  report.fgd_network = in.fgd->manifest.name;
  report.split = o.split;
  report.clips = n;
  report.sampler = sampler_label(plan);
  report.guidance_scale = plan.guidance_scale;
  if (in.pack->srd) report.max_bone_length_ratio = in.pack->manifest.srd_max_bone_length_ratio;
  const std::vector<StreamedRowPlan> streamed = plan_streamed_rows(in.pack->manifest, o, report);

  const torch::Tensor real_features = in.fgd->features(in.clips.dir_vec).contiguous();
  auto& vq = *in.pack->vqvae;  // the same at every seed
  const torch::Tensor reconstruction = vq.decode(vq.quantize_latent(vq.encode(in.clips.dir_vec)).quantized);
  // Each run samples every clip twice (own and shuffled audio) and streams it once per streamed row.
  const int64_t clips_per_run = n * (2 + static_cast<int64_t>(streamed.size()));
  for (int64_t k = 0; k < o.seed_count; ++k) {
    EvaluationOptions at = o;
    at.seed = o.seed + static_cast<uint64_t>(k);
    GenerationPlan at_plan = plan;
    at_plan.seed = plan.seed + static_cast<uint64_t>(k);
    report.runs.push_back(run_at_seed(in, real_features, reconstruction, at, at_plan, streamed, clips_per_run * k,
                                      clips_per_run * o.seed_count));
  }
  report.mean = mean_of_runs(report.runs);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

std::string format_evaluation_table(const EvaluationReport& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%s on %lld '%s' clips (sampler %s, guidance %.2f, FGD network %s)\n",
                r.model_name.c_str(), static_cast<long long>(r.clips), r.split.c_str(), r.sampler.c_str(),
                r.guidance_scale, r.fgd_network.c_str());
  out += line;
  if (r.runs.size() > 1) {
    std::snprintf(line, sizeof line, "mean of %zu runs, seeds %llu to %llu\n", r.runs.size(),
                  static_cast<unsigned long long>(r.runs.front().seed),
                  static_cast<unsigned long long>(r.runs.back().seed));
    out += line;
  }
  // The streamed rows' names are longer than the others'.
  int name_width = 24;
  for (const auto& c : r.mean.conditions) name_width = std::max(name_width, static_cast<int>(c.name.size()));
  std::snprintf(line, sizeof line, "%-*s %12s %10s %12s %10s %11s %12s %12s\n", name_width, "", "FGD", "BC frame",
                "other audio", "BC bone", "beats/clip", "Div official", "Div paper");
  out += line;
  auto cell = [](double v) {
    char b[32];
    if (std::isnan(v)) std::snprintf(b, sizeof b, "-");
    else std::snprintf(b, sizeof b, "%.4f", v);
    return std::string(b);
  };
  for (const auto& c : r.mean.conditions) {
    std::snprintf(line, sizeof line, "%-*s %12s %10s %12s %10s %11.2f %12s %12s\n", name_width, c.name.c_str(),
                  cell(c.fgd).c_str(), cell(c.bc_per_frame).c_str(), cell(c.bc_per_frame_other_audio).c_str(),
                  cell(c.bc_per_bone).c_str(), c.motion_beats_per_clip, cell(c.diversity_official).c_str(),
                  cell(c.diversity_paper).c_str());
    out += line;
  }
  const bool bones = r.mean.bone_length_error_mean >= 0.0;
  if (bones) {
    std::snprintf(line, sizeof line, "speaker decoder bone lengths vs the reference: mean error %.2f%%, max %.2f%%\n",
                  100.0 * r.mean.bone_length_error_mean, 100.0 * r.mean.bone_length_error_max);
    out += line;
    if (r.max_bone_length_ratio > 0.0) {
      std::snprintf(line, sizeof line, "the pack bounds them at x%g of the reference: %.4f%% of bone lengths moved\n",
                    r.max_bone_length_ratio, 100.0 * r.mean.bone_lengths_bounded);
      out += line;
    }
  }
  auto fgd_ratio = [](const EvaluationRun& run) { return run.condition("model").fgd / run.condition("mean pose").fgd; };
  std::snprintf(line, sizeof line, "model FGD / mean-pose FGD: %.4f\n", fgd_ratio(r.mean));
  out += line;
  if (!r.streamed.empty()) {
    std::snprintf(line, sizeof line, "streamed: sampler %s, hops of %lld frames, speech in %lld ms chunks\n",
                  r.stream_sampler.c_str(), static_cast<long long>(r.stream_hop_frames),
                  static_cast<long long>(kEvaluationChunkSamples * 1000 / kSpeechSampleRate));
    out += line;
  }
  for (const auto& row : r.streamed) {
    std::snprintf(line, sizeof line, "%s (latency %.3f s): FGD / model FGD %s\n", row.name.c_str(),
                  row.latency_seconds, cell(streamed_fgd_ratio(r, row)).c_str());
    out += line;
  }
  if (r.runs.size() > 1) {
    std::snprintf(line, sizeof line, "%-6s %10s %11s %10s %13s %11s %10s\n", "seed", "model FGD", "/ mean pose",
                  "BC frame", "shuffled BC", "bone mean", "bone max");
    out += line;
    for (const auto& run : r.runs) {
      std::snprintf(line, sizeof line, "%-6llu %10s %11s %10s %13s", static_cast<unsigned long long>(run.seed),
                    cell(run.condition("model").fgd).c_str(), cell(fgd_ratio(run)).c_str(),
                    cell(run.condition("model").bc_per_frame).c_str(),
                    cell(run.condition("model, shuffled audio").bc_per_frame).c_str());
      out += line;
      if (bones)
        std::snprintf(line, sizeof line, " %10.2f%% %9.2f%%\n", 100.0 * run.bone_length_error_mean,
                      100.0 * run.bone_length_error_max);
      else
        std::snprintf(line, sizeof line, "\n");
      out += line;
    }
  }
  return out;
}

namespace {

// An undefined score (NaN) is null.
nlohmann::ordered_json number(double v) {
  return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
}

nlohmann::ordered_json run_json(const EvaluationRun& run, bool bounded) {
  nlohmann::ordered_json j;
  j["conditions"] = nlohmann::ordered_json::array();
  for (const auto& c : run.conditions)
    j["conditions"].push_back({{"name", c.name},
                               {"fgd", number(c.fgd)},
                               {"bc_per_frame", number(c.bc_per_frame)},
                               {"bc_per_bone", number(c.bc_per_bone)},
                               {"bc_per_frame_other_audio", number(c.bc_per_frame_other_audio)},
                               {"bc_scored_clips", c.bc_scored_clips},
                               {"motion_beats_per_clip", c.motion_beats_per_clip},
                               {"diversity_official", number(c.diversity_official)},
                               {"diversity_paper", number(c.diversity_paper)}});
  if (run.bone_length_error_mean >= 0.0)
    j["speaker_decoder_bone_length_error"] = {{"mean", run.bone_length_error_mean},
                                              {"max", run.bone_length_error_max}};
  if (bounded) j["speaker_decoder_bone_length_error"]["bounded_fraction"] = run.bone_lengths_bounded;
  return j;
}

}  // namespace

nlohmann::ordered_json evaluation_json(const EvaluationReport& r) {
  nlohmann::ordered_json j;
  j["format"] = "c2g2-evaluation";
  j["format_version"] = 1;
  j["model"] = r.model_name;
  j["fgd_network"] = r.fgd_network;
  j["split"] = r.split;
  j["clips"] = r.clips;
  j["sampler"] = r.sampler;
  j["guidance_scale"] = r.guidance_scale;
  const bool bounded = r.max_bone_length_ratio > 0.0;
  if (bounded) j["max_bone_length_ratio"] = r.max_bone_length_ratio;
  j.update(run_json(r.mean, bounded));
  if (!r.streamed.empty()) {
    j["streamed"] = {{"sampler", r.stream_sampler},
                     {"hop_frames", r.stream_hop_frames},
                     {"chunk_samples", kEvaluationChunkSamples},
                     {"rows", nlohmann::ordered_json::array()}};
    for (const auto& row : r.streamed)
      j["streamed"]["rows"].push_back({{"name", row.name},
                                       {"lookahead_seconds", row.lookahead_seconds},
                                       {"latency_seconds", row.latency_seconds},
                                       {"fgd_over_model", number(streamed_fgd_ratio(r, row))}});
  }
  if (r.runs.size() > 1) {
    j["seeds"] = nlohmann::ordered_json::array();
    j["runs"] = nlohmann::ordered_json::array();
    for (const auto& run : r.runs) {
      j["seeds"].push_back(run.seed);
      nlohmann::ordered_json one = {{"seed", run.seed}};
      one.update(run_json(run, bounded));
      j["runs"].push_back(one);
    }
  }
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace c2g2
