// Sampler behaviour that does not need the golden data: take layout,
// schedule constants, DDIM, long takes, in-betweening, seeds, progress and
// cancellation — on a randomly initialised TED Expressive model.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "engine/gesture_engine.h"
#include "model/model_pack.h"
#include "sampler/ddim_sampler.h"
#include "sampler/ddpm_sampler.h"
#include "sampler/take_generator.h"
#include "sampler/take_layout.h"
#include "sampler/window_sampler.h"

namespace c2g2 {
namespace {

using sampler::crossfade_new_weight;
using sampler::crossfade_previous_weight;

std::shared_ptr<model::ModelPack> random_pack(bool with_srd = true) {
  torch::manual_seed(7);
  ModelPackManifest m;
  m.name = "random";
  m.skeleton = "ted_expressive";
  m.has_srd = with_srd;
  m.mean_dir_vec.assign(126, 0.f);
  m.licence = "test";
  auto pack = model::ModelPack::create(m);
  pack->vqvae->eval();
  pack->ldm->eval();
  if (pack->srd) pack->srd->eval();
  // A non-trivial codebook so quantisation is not degenerate.
  torch::NoGradGuard no_grad;
  pack->vqvae->quantize->codebook.normal_();
  if (pack->srd) pack->srd->quantize->codebook.normal_();
  return pack;
}

Waveform speech(double seconds) {
  Waveform w;
  w.samples.resize(static_cast<size_t>(seconds * 16000));
  for (size_t i = 0; i < w.samples.size(); ++i)
    w.samples[i] = 0.3f * std::sin(0.02f * i) * (0.5f + 0.5f * std::sin(0.0003f * i));
  return w;
}

GenerationOptions fast_options(uint64_t seed = 1) {
  GenerationOptions o;
  o.sampler = SamplerKind::kDdim;
  o.steps = 3;
  o.seed = seed;
  return o;
}

TEST(TakeLayout, FrameCountsWindowsAndCrossfade) {
  for (int64_t n = 1; n <= 6; ++n) {
    EXPECT_EQ(take_frame_count(n), 34 + 30 * (n - 1));
    EXPECT_EQ(sampler::windows_for_frames(take_frame_count(n)), n);
  }
  EXPECT_THROW(sampler::windows_for_frames(35), Error);
  EXPECT_THROW(sampler::windows_for_frames(10), Error);
  const float expected_new[] = {0.2f, 0.4f, 0.6f, 0.8f};
  for (int j = 0; j < 4; ++j) {
    EXPECT_FLOAT_EQ(crossfade_new_weight(j), expected_new[j]);
    EXPECT_FLOAT_EQ(crossfade_previous_weight(j) + crossfade_new_weight(j), 1.0f);
  }
  EXPECT_EQ(sampler::owning_window(29, 3), 0);
  EXPECT_EQ(sampler::owning_window(30, 3), 1);  // overlap frames belong to the later window
  EXPECT_EQ(sampler::owning_window(93, 3), 2);
}

TEST(VarianceSchedule, OfficialLinearScheduleConstants) {
  model::VarianceSchedule s(500);
  EXPECT_EQ(s->betas.size(0), 501);
  EXPECT_EQ(s->betas[0].item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(s->betas[1].item<float>(), 1e-4f);
  EXPECT_FLOAT_EQ(s->betas[500].item<float>(), 0.02f);
  EXPECT_EQ(s->alpha_bars[0].item<float>(), 1.0f);
  EXPECT_NEAR(s->alpha_bars[500].item<float>(), 0.00635, 5e-5);  // spec §6.3
  EXPECT_EQ(s->sigmas_inflex[1].item<float>(), 0.0f);
  EXPECT_TRUE(torch::all(s->alpha_bars.slice(0, 1) < s->alpha_bars.slice(0, 0, 500)).item<bool>());
  EXPECT_TRUE(torch::allclose(s->sigmas_flex, torch::sqrt(s->betas)));
}

TEST(Ddim, TimestepsAreEvenlySpacedFromOne) {
  const auto ts = sampler::ddim_timesteps(500, 50);
  ASSERT_EQ(ts.size(), 50u);
  EXPECT_EQ(ts.front(), 491);
  EXPECT_EQ(ts.back(), 1);
  for (size_t i = 1; i < ts.size(); ++i) EXPECT_EQ(ts[i - 1] - ts[i], 10);
  EXPECT_EQ(sampler::ddim_timesteps(500, 500).front(), 500);
  EXPECT_THROW(sampler::ddim_timesteps(500, 0), Error);
  EXPECT_THROW(sampler::ddim_timesteps(500, 501), Error);
}

TEST(Ddim, EtaZeroDrawsOnlyTheInitialNoise) {
  auto pack = random_pack(false);
  torch::NoGradGuard no_grad;
  torch::Tensor context = torch::randn({1, 34, 160});
  sampler::GuidedDenoiser denoiser(pack->ldm, context, 1.15);
  torch::Tensor x_T = torch::randn({1, 34, 128});
  model::RecordedNoise once({x_T});
  torch::Tensor a = sampler::sample_ddim(denoiser, *pack->ldm->diffusion_net->var_sched, {1, 34, 128}, 5, 0.0, once);
  EXPECT_EQ(once.used(), 1u);
  model::RecordedNoise again({x_T});
  torch::Tensor b = sampler::sample_ddim(denoiser, *pack->ldm->diffusion_net->var_sched, {1, 34, 128}, 5, 0.0, again);
  EXPECT_TRUE(torch::equal(a, b));
  EXPECT_TRUE(torch::isfinite(a).all().item<bool>());
}

TEST(Ddim, RepaintResamplingRunsEachStepButTheLastAgainFromFreshNoise) {
  auto pack = random_pack(false);
  torch::NoGradGuard no_grad;
  torch::Tensor context = torch::randn({1, 34, 160});
  sampler::GuidedDenoiser denoiser(pack->ldm, context, 1.15);
  const auto& schedule = *pack->ldm->diffusion_net->var_sched;
  sampler::RepaintTarget target;
  target.latent = torch::randn({1, 34, 128});
  target.mask = torch::zeros({34, 128});
  target.mask.slice(0, 0, 20).fill_(1.0f);
  std::vector<torch::Tensor> draws;
  for (int i = 0; i < 14; ++i) draws.push_back(torch::randn({1, 34, 128}));
  // Once per step: x_T and a draw for the known frames at each of 5 steps.
  model::RecordedNoise once(draws);
  const torch::Tensor single = sampler::sample_ddim(denoiser, schedule, {1, 34, 128}, 5, 0.0, once, &target);
  EXPECT_EQ(once.used(), 6u);
  // Twice: the 4 steps before the last add a re-noising draw and a second known draw each.
  target.passes = 2;
  model::RecordedNoise twice(draws);
  const torch::Tensor resampled = sampler::sample_ddim(denoiser, schedule, {1, 34, 128}, 5, 0.0, twice, &target);
  EXPECT_EQ(twice.used(), 14u);
  EXPECT_TRUE(torch::isfinite(resampled).all().item<bool>());
  EXPECT_FALSE(torch::allclose(single.slice(1, 20), resampled.slice(1, 20)));
  model::RecordedNoise ddpm(draws);
  EXPECT_THROW(sampler::sample_ddpm(denoiser, schedule, {1, 34, 128}, ddpm, {}, &target), Error);
}

TEST(TakeGeneration, LongTakeLengthAndDeterminism) {
  GestureModel model(random_pack());
  const Waveform w = speech(9.0);
  const GenerationResult a = generate(model, w, fast_options(4));
  EXPECT_EQ(a.unit.frames, take_frame_count(window_count(w.size())));
  EXPECT_EQ(a.sampled_windows.size(), static_cast<size_t>(window_count(w.size())));
  const GenerationResult b = generate(model, w, fast_options(4));
  EXPECT_EQ(a.unit.dirs, b.unit.dirs);
  const GenerationResult c = generate(model, w, fast_options(5));
  EXPECT_NE(a.unit.dirs, c.unit.dirs);
  EXPECT_FALSE(a.real.has_value());
}

TEST(TakeGeneration, SeedPosesConditionTheTake) {
  GestureModel model(random_pack(false));
  const Waveform w = speech(2.0);
  GenerationOptions o = fast_options();
  const GenerationResult mean_seed = generate(model, w, o);
  o.seed_poses.assign(4 * 126, 0.5f);
  const GenerationResult given_seed = generate(model, w, o);
  EXPECT_NE(mean_seed.unit.dirs, given_seed.unit.dirs);
  o.seed_poses.assign(10, 0.f);
  EXPECT_THROW(generate(model, w, o), Error);
  o.seed_poses.assign(4 * 126, std::nanf(""));
  EXPECT_THROW(generate(model, w, o), Error);
}

TEST(TakeGeneration, RealLengthOutputNeedsASpeakerDecoder) {
  const Waveform w = speech(2.0);
  GenerationOptions o = fast_options();
  o.reference_frame.assign(126, 0.1f);
  GestureModel with(random_pack(true));
  const GenerationResult r = generate(with, w, o);
  ASSERT_TRUE(r.real.has_value());
  EXPECT_EQ(r.real->representation, DirRepresentation::kRealLength);
  EXPECT_EQ(r.real->frames, r.unit.frames);
  GestureModel without(random_pack(false));
  EXPECT_THROW(generate(without, w, o), Error);
  o.reference_frame.assign(5, 0.f);
  EXPECT_THROW(generate(with, w, o), Error);
}

// The largest |log(length / reference length)| over a real-length take.
double worst_log_length_ratio(const Motion& real, const std::vector<float>& reference) {
  double worst = 0.0;
  for (int64_t f = 0; f < real.frames; ++f)
    for (size_t b = 0; b < reference.size(); b += 3) {
      const float* v = real.dirs.data() + f * 126 + b;
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double ref = std::sqrt(reference[b] * reference[b] + reference[b + 1] * reference[b + 1] +
                                   reference[b + 2] * reference[b + 2]);
      worst = std::max(worst, std::abs(std::log(len / ref)));
    }
  return worst;
}

TEST(TakeGeneration, PackBoneLengthBoundHoldsOverWindowsAndInbetweening) {
  const Waveform w = speech(6.0);  // 3 windows: the bound must survive their cross-fades
  GenerationOptions o = fast_options();
  for (int i = 0; i < 126; ++i) o.reference_frame.push_back(0.05f + 0.01f * static_cast<float>(i % 7));
  GestureModel plain(random_pack(true));
  const GenerationResult unbounded = generate(plain, w, o);
  ASSERT_GT(worst_log_length_ratio(*unbounded.real, o.reference_frame), std::log(1.5))
      << "the random decoder stays inside the bound: nothing is tested";

  auto pack = random_pack(true);
  pack->manifest.srd_max_bone_length_ratio = 1.1;
  GestureModel bounded(pack);
  const GenerationResult take = generate(bounded, w, o);
  EXPECT_EQ(take.unit.dirs, unbounded.unit.dirs) << "the bound touched the unit motion";
  EXPECT_LE(worst_log_length_ratio(*take.real, o.reference_frame), std::log(1.1) + 1e-5);
  GenerationOptions edit_options = o;
  edit_options.seed = 2;
  const GenerationResult edit_real = inbetween(bounded, w, take.unit, 20, 40, edit_options);
  ASSERT_TRUE(edit_real.real.has_value());
  EXPECT_LE(worst_log_length_ratio(*edit_real.real, o.reference_frame), std::log(1.1) + 1e-5);
}

TEST(TakeGeneration, InbetweeningKeepsKnownFramesAndSamplesOnlyTouchedWindows) {
  GestureModel model(random_pack(false));
  const Waveform w = speech(9.0);  // 5 windows, 154 frames
  const GenerationResult keep = generate(model, w, fast_options(1));
  const int64_t begin = 50, end = 75;  // crosses the window 1 / window 2 boundary
  const GenerationResult edit = inbetween(model, w, keep.unit, begin, end, fast_options(2));
  EXPECT_EQ(edit.sampled_windows, (std::vector<int64_t>{1, 2}));
  ASSERT_EQ(edit.unit.frames, keep.unit.frames);
  for (int64_t f = 0; f < keep.unit.frames; ++f) {
    const auto k = keep.unit.dirs.begin() + f * 126, e = edit.unit.dirs.begin() + f * 126;
    const bool same = std::equal(k, k + 126, e);
    if (f < begin - 4 || f >= end + 4) EXPECT_TRUE(same) << "kept frame " << f << " changed";
    if (f >= begin && f < end) EXPECT_FALSE(same) << "frame " << f << " was not regenerated";
  }
  EXPECT_THROW(inbetween(model, w, keep.unit, 80, 80, fast_options()), Error);
  EXPECT_THROW(inbetween(model, w, keep.unit, -1, 10, fast_options()), Error);
  EXPECT_THROW(inbetween(model, speech(2.0), keep.unit, 0, 10, fast_options()), Error);  // wrong take length
}

TEST(TakeGeneration, ProgressCoversEveryStepAndCancellationStops) {
  GestureModel model(random_pack(false));
  const Waveform w = speech(5.0);  // 3 windows
  GenerationOptions o = fast_options();
  std::vector<std::pair<int64_t, int64_t>> calls;
  o.progress = [&](int64_t done, int64_t total) {
    calls.emplace_back(done, total);
    return true;
  };
  generate(model, w, o);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), std::make_pair(int64_t(9), int64_t(9)));
  for (size_t i = 1; i < calls.size(); ++i) EXPECT_GE(calls[i].first, calls[i - 1].first);

  int64_t seen = 0;
  o.progress = [&](int64_t done, int64_t) {
    seen = done;
    return done < 4;  // cancel at the 5th step
  };
  try {
    generate(model, w, o);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCancelled);
  }
  EXPECT_EQ(seen, 4);
}

TEST(TakeGeneration, AsRunUsesBatchStatisticsInTheAudioEncoder) {
  auto pack = random_pack(false);
  torch::NoGradGuard no_grad;
  torch::Tensor wav = torch::randn({1, 36266}) * 0.2;
  torch::Tensor seed = torch::zeros({4, 126});
  torch::Tensor intended = sampler::window_context(*pack, wav, seed, false);
  torch::Tensor as_run = sampler::window_context(*pack, wav, seed, true);
  EXPECT_FALSE(torch::allclose(intended, as_run));
  // Batch statistics leave the model untouched.
  EXPECT_TRUE(torch::equal(intended, sampler::window_context(*pack, wav, seed, false)));
}

TEST(TakeGeneration, TedGestureConfigurationGeneratesItsOwnSkeleton) {
  torch::manual_seed(3);
  ModelPackManifest m;
  m.name = "random-ted";
  m.skeleton = "ted_gesture";
  m.pose_dim = 27;
  m.vq_hidden = m.latent_dim = 64;
  m.has_srd = true;
  m.mean_dir_vec.assign(27, 0.f);
  auto pack = model::ModelPack::create(m);
  pack->vqvae->eval();
  pack->ldm->eval();
  pack->srd->eval();
  GestureModel model(pack);
  GenerationOptions o = fast_options();
  o.reference_frame.assign(27, 0.2f);
  const GenerationResult r = generate(model, speech(3.0), o);
  EXPECT_EQ(r.unit.skeleton, SkeletonKind::kTedGesture);
  EXPECT_EQ(r.unit.dirs.size(), static_cast<size_t>(r.unit.frames * 27));
  ASSERT_TRUE(r.real.has_value());
  EXPECT_EQ(r.real->dirs.size(), r.unit.dirs.size());
  EXPECT_NO_THROW(r.unit.validate("ted gesture take"));
}

TEST(TakeGeneration, RejectsUnusableAudio) {
  GestureModel model(random_pack(false));
  EXPECT_THROW(generate(model, Waveform{}, fast_options()), Error);
  Waveform wrong_rate = speech(1.0);
  wrong_rate.sample_rate = 44100;
  EXPECT_THROW(generate(model, wrong_rate, fast_options()), Error);
}

}  // namespace
}  // namespace c2g2
