#include "sampler/rolling_window.h"

#include "audio/audio_windows.h"
#include "core/error.h"
#include "model/model_pack.h"
#include "sampler/compute_threads_scope.h"
#include "sampler/window_sampler.h"

namespace c2g2::sampler {
namespace {

torch::Tensor rows(const std::vector<float>& values, int64_t width) {
  return torch::from_blob(const_cast<float*>(values.data()), {int64_t(values.size()) / width, width}, torch::kFloat32)
      .clone();
}

std::vector<float> values(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

}  // namespace

RollingSampler::RollingSampler(const model::ModelPack& pack, const GenerationPlan& plan, int64_t repaint_passes)
    : pack_(pack), run_(std::make_unique<SamplerRun>(pack, plan)), repaint_passes_(repaint_passes) {
  const std::vector<float> rest = encode(std::vector<float>(size_t(kWindowFrames * pack_.dims.pose_dim), 0.0f));
  const auto middle = rest.begin() + (kWindowFrames / 2) * pack_.dims.latent_dim;
  rest_latent_.assign(middle, middle + pack_.dims.latent_dim);
}

RollingSampler::~RollingSampler() = default;

std::vector<float> RollingSampler::encode(const std::vector<float>& frames) const {
  torch::NoGradGuard no_grad;
  if (frames.size() != size_t(kWindowFrames * pack_.dims.pose_dim))
    fail(ErrorCode::kInternal, "a window of the wrong shape to encode");
  return values(pack_.vqvae.ptr()->encode(rows(frames, pack_.dims.pose_dim).unsqueeze(0))[0]);
}

int64_t RollingSampler::latent_dim() const { return pack_.dims.latent_dim; }

RollingResult RollingSampler::sample(const RollingWindow& window, const std::function<bool()>& keep_going) const {
  return sample_together({&window}, keep_going)[0];
}

std::vector<RollingResult> RollingSampler::sample_together(const std::vector<const RollingWindow*>& windows,
                                                           const std::function<bool()>& keep_going) const {
  torch::NoGradGuard no_grad;
  ComputeThreadsScope threads(run_->plan().threads);
  const auto& d = pack_.dims;
  std::vector<torch::Tensor> contexts, latents, masks;
  std::vector<model::FrameAnchoredNoise> noises;
  noises.reserve(windows.size());  // BatchedNoise points into it
  for (const RollingWindow* window : windows) {
    if (window->frames.size() != size_t(kWindowFrames * d.pose_dim) ||
        window->latents.size() != size_t(kWindowFrames * d.latent_dim) ||
        window->audio.size() != size_t(kWindowSamples) || window->known < kSeedFrames ||
        window->known > kWindowFrames)
      fail(ErrorCode::kInternal, "a rolling window of the wrong shape");
    const torch::Tensor frames = rows(window->frames, d.pose_dim);
    torch::Tensor mask = torch::zeros({kWindowFrames, 1});
    mask.slice(0, 0, window->known).fill_(1.0f);
    torch::Tensor latent = rows(window->latents, d.latent_dim);
    if (!window->keyframe_rows.empty()) {
      const torch::Tensor encoded = pack_.vqvae.ptr()->encode(frames.unsqueeze(0));
      for (const int64_t row : window->keyframe_rows) {
        if (row < window->known || row >= kWindowFrames)
          fail(ErrorCode::kInternal, "a keyframe row outside the window's new frames");
        latent[row] = encoded[0][row];
        mask[row] = 1.0f;
      }
    }
    // Each window's own context: as-run statistics are one window's, as when it is sampled alone.
    contexts.push_back(window_context(pack_, rows(window->audio, kWindowSamples), frames.slice(0, 0, kSeedFrames),
                                      run_->plan().as_run));
    latents.push_back(latent);
    masks.push_back(mask.expand({-1, d.latent_dim}));
    noises.emplace_back(window->seed, window->first_frame);
  }
  RepaintTarget target;
  target.latent = torch::stack(latents);
  target.mask = torch::stack(masks);
  target.passes = repaint_passes_;
  std::vector<model::NoiseSource*> sources;
  for (model::FrameAnchoredNoise& n : noises) sources.push_back(&n);
  model::BatchedNoise noise(std::move(sources));
  StepHooks hooks;
  if (keep_going) hooks.progress = [&](int64_t, int64_t) { return keep_going(); };
  const torch::Tensor sampled = sample_latent(*run_, torch::cat(contexts), noise, &target, keep_going ? &hooks : nullptr);
  // The known frames keep their latents exactly, so their codes do not change.
  const torch::Tensor latent = target.latent * target.mask + sampled * (1 - target.mask);
  std::vector<RollingResult> results;
  for (size_t i = 0; i < windows.size(); ++i) {  // one by one: the decoder's numbers do not depend on the batch
    const torch::Tensor window_latent = latent.slice(0, int64_t(i), int64_t(i) + 1);
    results.push_back({values(decode_window(pack_, window_latent)[0]), values(window_latent[0])});
  }
  return results;
}

std::vector<float> RollingSampler::decode_real_length(const std::vector<float>& latents,
                                                      const std::vector<float>& reference, int64_t first_frame) const {
  torch::NoGradGuard no_grad;
  ComputeThreadsScope threads(run_->plan().threads);
  const auto& d = pack_.dims;
  if (latents.size() != size_t(kWindowFrames * d.latent_dim) || reference.size() != size_t(d.pose_dim))
    fail(ErrorCode::kInternal, "a window's latents or reference of the wrong shape to speaker-decode");
  // Only an as-run plan draws (the refitted codebook): anchored as the window's sampling noise is.
  model::FrameAnchoredNoise noise(run_->plan().seed, first_frame);
  return values(speaker_decode(pack_, rows(latents, d.latent_dim).unsqueeze(0), rows(reference, d.pose_dim),
                               run_->plan().as_run, noise)[0]);
}

std::vector<float> RollingSampler::bound_real_length(const std::vector<float>& frames,
                                                     const std::vector<float>& reference) const {
  const auto& d = pack_.dims;
  return values(
      sampler::bound_real_length(pack_, rows(frames, d.pose_dim).unsqueeze(0), rows(reference, d.pose_dim))[0]);
}

}  // namespace c2g2::sampler
