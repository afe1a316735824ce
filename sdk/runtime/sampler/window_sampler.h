// One 34-frame window end to end: conditioning (seed latent + audio
// features), reverse diffusion (DDPM or DDIM, optionally repainting), then
// quantise with the VQ-VAE codebook and decode; optionally the speaker
// decoder's real-length output from the same latent.
#pragma once

#include <torch/torch.h>

#include <memory>

#include "model/model_pack.h"
#include "model/noise_source.h"
#include "sampler/ddpm_sampler.h"
#include "sampler/device_noise_predictor.h"
#include "sampler/fast_noise_predictor.h"
#include "sampler/generation_plan.h"
#include "sampler/step_observer.h"

namespace c2g2::sampler {

struct WindowResult {
  torch::Tensor latent;   // 1×34×d, x_0 of the sampler
  torch::Tensor dir_vec;  // 1×34×D, model space (unit − mean)
};

// Seed frames are 4×D in model space; `wav` is 1×L at 16 kHz.
torch::Tensor window_context(const model::ModelPack& pack, const torch::Tensor& wav, const torch::Tensor& seed,
                             bool as_run);

// What a run builds once from its plan and reuses for every window: the
// noise predictor's copy on the plan's GPU, or else the
// fused noise predictor (null when the libtorch modules are to be used:
// fast_kernels off, or no AVX2 or AVX-512 set within the plan's kernel_isa on
// this CPU, where the portable kernels would be slower than libtorch) and, for DDPM with a step count other than
// the pack's schedule, the re-spaced schedule.
class SamplerRun {
 public:
  SamplerRun(const model::ModelPack& pack, const GenerationPlan& plan);
  ~SamplerRun();

  const model::ModelPack& pack() const { return pack_; }
  const GenerationPlan& plan() const { return plan_; }
  FastNoisePredictor* fast_predictor() const { return fast_.get(); }
  const DeviceNoisePredictor* device_predictor() const { return device_.get(); }
  const model::VarianceScheduleImpl& schedule() const;

 private:
  const model::ModelPack& pack_;
  const GenerationPlan& plan_;
  std::unique_ptr<FastNoisePredictor> fast_;
  std::unique_ptr<DeviceNoisePredictor> device_;  // the plan's GPU, or null
  model::VarianceSchedule respaced_{nullptr};
};

// The sampler's x_0 (B×34×d) for B windows' contexts (B×34×(d+32),
// window_context), one guided network call a step for all of them; `noise`
// draws B×… shapes (model::BatchedNoise gives each window its own source).
torch::Tensor sample_latent(const SamplerRun& run, const torch::Tensor& context, model::NoiseSource& noise,
                            const RepaintTarget* repaint = nullptr, const StepHooks* hooks = nullptr);

// The sampler's x_0 (1×34×d) alone, and its quantised decode (1×34×D):
// the two halves of sample_window, for callers that change the latent in
// between (the rolling window of a live stream).
torch::Tensor sample_window_latent(const SamplerRun& run, const torch::Tensor& wav, const torch::Tensor& seed,
                                   model::NoiseSource& noise, const RepaintTarget* repaint = nullptr,
                                   const StepHooks* hooks = nullptr);
torch::Tensor decode_window(const model::ModelPack& pack, const torch::Tensor& latent);

WindowResult sample_window(const SamplerRun& run, const torch::Tensor& wav, const torch::Tensor& seed,
                           model::NoiseSource& noise, const RepaintTarget* repaint = nullptr,
                           const StepHooks* hooks = nullptr);

// Real-length bone vectors (1×34×D) from a window latent and a reference
// frame (1×D), through the SRD's own quantiser. In as-run mode the codebook is
// refitted to this latent first, as the official scripts' train-mode SRD does.
// A pack with srd.max_bone_length_ratio gets its bone lengths bounded.
torch::Tensor speaker_decode(const model::ModelPack& pack, const torch::Tensor& latent,
                             const torch::Tensor& reference_frame, bool as_run, model::NoiseSource& noise);
// The pack's bone-length bound (if any) on real-length frames (1×T×D): takes
// apply it again after cross-fading windows, which can shorten a bone.
torch::Tensor bound_real_length(const model::ModelPack& pack, const torch::Tensor& real,
                                const torch::Tensor& reference_frame);

}  // namespace c2g2::sampler
