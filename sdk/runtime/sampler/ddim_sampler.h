// DDIM over S of the schedule's steps — the fast path. Steps are
// {1, 1+c, 1+2c, …} (c = T/S) visited downwards, with the same guidance as
// DDPM; η = 0 is deterministic, η = 1 has DDPM-like variance. Repainting works
// as in DDPM: the known part of x_t is overwritten before every step; with
// repaint->passes > 1 each step but the last is resampled (RePaint): its
// result is noised back to the step's level and the step run again.
#pragma once

#include <torch/torch.h>

#include "model/noise_source.h"
#include "model/variance_schedule.h"
#include "sampler/guided_denoiser.h"
#include "sampler/reverse_step.h"
#include "sampler/step_observer.h"

namespace c2g2::sampler {

// The visited timesteps, highest first.
std::vector<int64_t> ddim_timesteps(int64_t schedule_steps, int64_t steps);

torch::Tensor sample_ddim(const GuidedDenoiser& denoiser, const model::VarianceScheduleImpl& schedule,
                          at::IntArrayRef latent_shape, int64_t steps, double eta, model::NoiseSource& noise,
                          const RepaintTarget* repaint = nullptr, const StepHooks* hooks = nullptr);

}  // namespace c2g2::sampler
