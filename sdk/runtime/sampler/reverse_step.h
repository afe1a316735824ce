// The pieces every reverse-diffusion loop shares: progress/cancellation, the
// repainting overwrite of the known latent frames, and the guided ε with the
// trajectory hook.
#pragma once

#include <torch/torch.h>

#include "model/noise_source.h"
#include "sampler/guided_denoiser.h"
#include "sampler/step_observer.h"

namespace c2g2::sampler {

// Known latent frames to keep (repainting / in-betweening). At every step the
// masked part of x_t is overwritten by a forward-noised copy of `latent`.
struct RepaintTarget {
  torch::Tensor latent;  // B×T×d (or 1×T×d broadcast), continuous quant_conv(E(gt))
  torch::Tensor mask;    // T×d or B×T×d, 1 where known
  // RePaint resampling (DDIM only): every step but the last runs this many
  // times, x_t re-noised from the step's result between the passes, so that
  // the new frames agree with the known ones where they meet. 1 = none.
  int64_t passes = 1;
};

// Reports progress; throws ErrorCode::kCancelled when the hook says stop.
void report_progress(const StepHooks* hooks, int64_t done, int64_t total);

// x_t ← mask·(√ᾱ_t·g + √(1−ᾱ_t)·e) + (1 − mask)·x_t with a fresh draw e.
// `alpha_bar` is the 0-dim schedule entry, keeping the reference's float32
// arithmetic.
torch::Tensor impose_known(const RepaintTarget& target, const torch::Tensor& x_t, const torch::Tensor& alpha_bar,
                           model::NoiseSource& noise);

// Guided ε at step t; passes x_t and the raw network output to the
// trajectory hook when there is one.
torch::Tensor observed_eps(const GuidedDenoiser& denoiser, const torch::Tensor& x_t, int64_t t,
                           const torch::Tensor& betas, const StepHooks* hooks);

}  // namespace c2g2::sampler
