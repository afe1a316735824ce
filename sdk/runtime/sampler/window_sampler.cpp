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

namespace {

std::unique_ptr<FastNoisePredictor> make_fast_predictor(const model::ModelPack& pack, const GenerationPlan& plan) {
  // The portable kernels are slower than the libtorch modules: only a vector set is worth it.
  if (plan.device != ComputeDevice::kCpu || !plan.fast_kernels || kernels::select_kernels(plan.kernel_isa).isa == kernels::Isa::kPortable) return nullptr;
  try {
    return std::make_unique<FastNoisePredictor>(*pack.ldm->diffusion_net->net,
                                                FastNoisePredictorOptions{plan.threads, plan.kernel_isa, plan.precision});
  } catch (const Error& e) {
    // Widths the kernels do not tile (heads under 32 channels): the libtorch path serves them.
    if (e.code() != ErrorCode::kModelIncompatible) throw;
    return nullptr;
  }
}

}  // namespace

SamplerRun::SamplerRun(const model::ModelPack& pack, const GenerationPlan& plan)
    : pack_(pack), plan_(plan), fast_(make_fast_predictor(pack, plan)) {
  require_compute_device(plan.device, "device");
  if (plan.device == ComputeDevice::kCuda)
    device_ = std::make_unique<DeviceNoisePredictor>(*pack.ldm->diffusion_net->net, pack.dims, torch::Device(torch::kCUDA));
  if (plan.sampler == SamplerKind::kDdpm && plan.steps != pack.ldm.ptr()->diffusion_net->var_sched->num_steps)
    respaced_ = model::VarianceSchedule(plan.steps, pack.manifest.beta_1, pack.manifest.beta_T);
}

SamplerRun::~SamplerRun() = default;

const model::VarianceScheduleImpl& SamplerRun::schedule() const {
  return respaced_ ? *respaced_ : *pack_.ldm.ptr()->diffusion_net->var_sched;
}

torch::Tensor sample_window_latent(const SamplerRun& run, const torch::Tensor& wav, const torch::Tensor& seed,
                                   model::NoiseSource& noise, const RepaintTarget* repaint, const StepHooks* hooks) {
  torch::NoGradGuard no_grad;
  return sample_latent(run, window_context(run.pack(), wav, seed, run.plan().as_run), noise, repaint, hooks);
}

torch::Tensor sample_latent(const SamplerRun& run, const torch::Tensor& context, model::NoiseSource& noise,
                            const RepaintTarget* repaint, const StepHooks* hooks) {
  torch::NoGradGuard no_grad;
  const model::ModelPack& pack = run.pack();
  const GenerationPlan& plan = run.plan();
  const auto& d = pack.dims;
  GuidedDenoiser denoiser(pack.ldm, context, plan.guidance_scale, run.fast_predictor(), run.device_predictor());
  const std::vector<int64_t> shape = {context.size(0), d.frames, d.latent_dim};
  if (plan.sampler == SamplerKind::kDdim)
    return sample_ddim(denoiser, run.schedule(), shape, plan.steps, plan.ddim_eta, noise, repaint, hooks);
  DdpmOptions ddpm;
  ddpm.smoothing_t0 = pack.manifest.smoothing_t0;
  return sample_ddpm(denoiser, run.schedule(), shape, noise, ddpm, repaint, hooks);
}

torch::Tensor decode_window(const model::ModelPack& pack, const torch::Tensor& latent) {
  torch::NoGradGuard no_grad;
  return pack.vqvae.ptr()->decode(pack.vqvae.ptr()->quantize_latent(latent).quantized);
}

WindowResult sample_window(const SamplerRun& run, const torch::Tensor& wav, const torch::Tensor& seed,
                           model::NoiseSource& noise, const RepaintTarget* repaint, const StepHooks* hooks) {
  WindowResult r;
  r.latent = sample_window_latent(run, wav, seed, noise, repaint, hooks);
  r.dir_vec = decode_window(run.pack(), r.latent);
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
