// What a user asks of a run: every field optional, defaulting to the pack's
// sampler_defaults and the model's guidance. Checked and resolved once, into
// a GenerationPlan (sampler/generation_plan.h), before anything is sampled.
// Torch-free: shared by the engine, the C ABI and the CLI.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/limits.h"
#include "sampler/compute_device.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2 {

enum class SamplerKind { kDdpm, kDdim };

// A keyframe: the take passes exactly through `pose` (pose_dim unit direction
// vectors, mean pose not subtracted) at `frame`.
struct KeyframePin {
  int64_t frame = 0;
  std::vector<float> pose;
};

// The per-run scalars (c2g2_run_options).
struct RunSettings {
  std::optional<SamplerKind> sampler;  // empty = the pack's
  // 0 = the sampler's default. DDPM with S steps other than the pack's
  // schedule uses a fresh linear schedule of S steps (as the official 50-step
  // runs do).
  int64_t steps = 0;
  std::optional<double> ddim_eta;  // empty = the pack's
  // Classifier-free guidance scale; empty = the pack's (manifest
  // diffusion.guidance_scale). 0 ignores the speech, 1 samples it plainly.
  std::optional<double> guidance_scale;
  std::optional<uint64_t> seed;  // empty = the pack's
  // The official scripts never call eval(): the audio encoder's BatchNorm then
  // uses batch statistics and the SRD refits its codebook to each batch.
  // Off by default (the intended behaviour); on reproduces the paper's runs.
  bool as_run = false;
  // Frames within this distance of a pin are regenerated to lead into it.
  int64_t pin_radius = kDefaultPinRadius;
  // Compute threads; 0 = all hardware cores.
  int threads = 0;
  // Run the noise predictor through the fused inference kernels (same ε to
  // float rounding, several times faster) where the CPU has AVX2 or AVX-512;
  // elsewhere, and with false, the libtorch modules run it.
  bool fast_kernels = true;
  // The most the fused kernels may use (sampler/isa_setting.h); empty = what
  // the CPU has, capped by $C2G2_ISA.
  std::optional<sampler::kernels::Isa> isa;
  // What the fused kernels' GEMMs compute in (sampler/precision_setting.h);
  // empty = $C2G2_PRECISION, else float32.
  std::optional<sampler::kernels::Precision> precision;
  // Where the noise predictor runs; CUDA needs a libtorch built with it.
  ComputeDevice device = ComputeDevice::kCpu;
};

struct GenerationOptions : RunSettings {
  // 4 × pose_dim unit direction vectors (mean pose not subtracted) seeding the
  // first window; empty = the dataset mean pose.
  std::vector<float> seed_poses;
  // Keyframe pins, ascending by frame, one per frame.
  std::vector<KeyframePin> pins;
  // pose_dim real-length bone vectors of the speaker (one frame); when given,
  // a real-length motion is produced as well by the speaker decoder.
  std::vector<float> reference_frame;
  // (steps done, steps total) over the whole take; return false to cancel.
  std::function<bool(int64_t done, int64_t total)> progress;
};

}  // namespace c2g2
