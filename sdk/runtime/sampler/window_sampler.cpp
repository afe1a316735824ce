#include "sampler/window_sampler.h"

#include "core/error.h"
#include "model/bone_length_bound.h"
#include "model/quantizer.h"
#include "sampler/ddim_sampler.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2::sampler {

torch::Tensor window_context(const model::ModelPack& pack, const torch::Tensor& wav, const torch::Tensor& seed,
                             bool as_run) {
  const auto& d = pack.dims;
  // The whole 34 frames go through the frozen encoder alone, without quant_conv.
  torch::Tensor seed_latent = pack.vqvae.ptr()->encode_seed_frames(seed.unsqueeze(0), d.frames);
  torch::Tensor audio = pack.ldm.ptr()->audio_encoder->forward(wav, nullptr, /*batch_statistics=*/as_run);
  return model::LatentDiffusionImpl::assemble_context(seed_latent, audio);
}

int64_t sampler_steps(const model::ModelPack& pack, const GenerationOptions& options) {
  if (options.steps < 0) fail(ErrorCode::kInvalidArgument, "steps must be positive");
  if (options.steps > 0) return options.steps;
  if (options.sampler == SamplerKind::kDdpm) return pack.manifest.num_steps;
  return pack.manifest.default_sampler == "ddim" ? pack.manifest.default_steps : 50;
}

double sampler_guidance_scale(const model::ModelPack& pack, const GenerationOptions& options) {
  const double scale = options.guidance_scale.value_or(pack.manifest.guidance_scale);
  if (options.guidance_scale && !(scale >= 0.0 && scale <= kMaxGuidanceScale))
    fail(ErrorCode::kInvalidArgument, "guidance scale must be in [0, " + std::to_string(kMaxGuidanceScale) + "], got " +
                                          std::to_string(scale));
  return scale;
}

std::unique_ptr<FastNoisePredictor> make_fast_predictor(const model::ModelPack& pack,
                                                        const GenerationOptions& options) {
  if (!options.fast_kernels || !kernels::avx512_kernels()) return nullptr;
  try {
    return std::make_unique<FastNoisePredictor>(*pack.ldm->diffusion_net->net, FastNoisePredictorOptions{options.threads});
  } catch (const Error& e) {
    // Widths the kernels do not tile (heads under 32 channels): the libtorch path serves them.
    if (e.code() != ErrorCode::kModelIncompatible) throw;
    return nullptr;
  }
}

WindowResult sample_window(const model::ModelPack& pack, const torch::Tensor& wav, const torch::Tensor& seed,
                           const GenerationOptions& options, model::NoiseSource& noise, FastNoisePredictor* fast,
                           const RepaintTarget* repaint, const StepHooks* hooks) {
  torch::NoGradGuard no_grad;
  const auto& d = pack.dims;
  GuidedDenoiser denoiser(pack.ldm, window_context(pack, wav, seed, options.as_run),
                          sampler_guidance_scale(pack, options), fast);
  const std::vector<int64_t> shape = {1, d.frames, d.latent_dim};
  const int64_t steps = sampler_steps(pack, options);
  const auto& schedule = *pack.ldm.ptr()->diffusion_net->var_sched;
  WindowResult r;
  if (options.sampler == SamplerKind::kDdim) {
    r.latent = sample_ddim(denoiser, schedule, shape, steps, options.ddim_eta, noise, repaint, hooks);
  } else {
    DdpmOptions ddpm;
    ddpm.smoothing_t0 = pack.manifest.smoothing_t0;
    if (steps == schedule.num_steps) {
      r.latent = sample_ddpm(denoiser, schedule, shape, noise, ddpm, repaint, hooks);
    } else {
      model::VarianceSchedule respaced(steps, pack.manifest.beta_1, pack.manifest.beta_T);
      r.latent = sample_ddpm(denoiser, *respaced, shape, noise, ddpm, repaint, hooks);
    }
  }
  r.dir_vec = pack.vqvae.ptr()->decode(pack.vqvae.ptr()->quantize_latent(r.latent).quantized);
  return r;
}

torch::Tensor speaker_decode(const model::ModelPack& pack, const torch::Tensor& latent,
                             const torch::Tensor& reference_frame, bool as_run, model::NoiseSource& noise) {
  if (!pack.srd) fail(ErrorCode::kInvalidArgument, "model pack '" + pack.manifest.name + "' has no speaker decoder");
  torch::NoGradGuard no_grad;
  torch::Tensor real;
  if (!as_run) {
    real = pack.srd.ptr()->decode(pack.srd.ptr()->quantize_latent(latent).quantized, reference_frame);
  } else {
    // A private train-mode quantiser: initialised from this batch, then used.
    model::Quantizer refit(pack.dims.codebook_size, pack.dims.latent_dim);
    refit->train();
    real = pack.srd.ptr()->decode(refit(latent, &noise).quantized, reference_frame);
  }
  return bound_real_length(pack, real, reference_frame);
}

torch::Tensor bound_real_length(const model::ModelPack& pack, const torch::Tensor& real,
                                const torch::Tensor& reference_frame) {
  const double bound = pack.manifest.srd_max_bone_length_ratio;
  return bound > 0.0 ? model::bound_bone_lengths(real, reference_frame, bound) : real;
}

}  // namespace c2g2::sampler
