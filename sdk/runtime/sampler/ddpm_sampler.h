// The official DDPM reverse loop (LatentDiffusionNet.latent_sample and its
// repainting twin), draw for draw: x_T, then per step z, the repaint noise, and
// for 1 < t < 25 the temporally correlated replacement noise.
#pragma once

#include <torch/torch.h>

#include "model/noise_source.h"
#include "model/variance_schedule.h"
#include "sampler/guided_denoiser.h"
#include "sampler/reverse_step.h"
#include "sampler/step_observer.h"

namespace c2g2::sampler {

struct DdpmOptions {
  // t0 of the smoothing noise: an absolute step number, independent of S.
  int64_t smoothing_t0 = 25;
};

// Returns x_0 (B×T×d), not re-masked.
torch::Tensor sample_ddpm(const GuidedDenoiser& denoiser, const model::VarianceScheduleImpl& schedule,
                          at::IntArrayRef latent_shape, model::NoiseSource& noise, const DdpmOptions& options = {},
                          const RepaintTarget* repaint = nullptr, const StepHooks* hooks = nullptr);

}  // namespace c2g2::sampler
