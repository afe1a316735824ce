// A run's options checked against the model and the take and resolved once
// (validate, then run): the samplers take this plan and trust it. Every
// option's check is written here once; the session's setters call the same
// checks so that a bad value is refused where it enters.
// Torch-free.
#pragma once

#include <cstdint>
#include <vector>

#include "io/model_pack_manifest.h"
#include "sampler/generation_options.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2 {

struct GenerationPlan {
  SamplerKind sampler = SamplerKind::kDdpm;
  int64_t steps = 0;  // reverse steps per window
  double ddim_eta = 0.0;
  double guidance_scale = 1.0;
  uint64_t seed = 0;
  bool as_run = false;
  bool fast_kernels = true;
  // The most the fused kernels may use: the run's cap, $C2G2_ISA and the CPU's.
  sampler::kernels::Isa kernel_isa = sampler::kernels::Isa::kAvx512;
  // What the fused kernels' GEMMs compute in: the run's, else $C2G2_PRECISION;
  // bf16 only where oneDNN runs it under kernel_isa.
  sampler::kernels::Precision precision = sampler::kernels::Precision::kFp32;
  ComputeDevice device = ComputeDevice::kCpu;  // whether it is available: SamplerRun
  int threads = 1;  // ≥ 1
  int64_t pin_radius = kDefaultPinRadius;
  int64_t take_frames = 0;
  // Bone vectors within the bounds of core/limits.h (motion/bone_vector_check.h).
  std::vector<float> seed_poses;       // empty (the mean pose) or seed frames × pose_dim, each ≤ 10 long
  std::vector<KeyframePin> pins;       // inside the take, ascending, one per frame, bones 1e-6 to 10 long
  std::vector<float> reference_frame;  // empty or pose_dim, bones 1e-6 to 10 m; the pack has a speaker decoder
};

// What a run uses for an option left at its default, and the pack-dependent
// limits (c2g2_model_option_limits).
struct OptionDefaults {
  SamplerKind sampler = SamplerKind::kDdpm;
  int64_t ddpm_steps = 0;
  int64_t ddim_steps = 0;
  int64_t max_ddim_steps = 0;  // the schedule's length
  double ddim_eta = 0.0;
  double guidance_scale = 1.0;
  uint64_t seed = 0;
};
OptionDefaults option_defaults(const ModelPackManifest& manifest);

// `take_frames` is the length of the take the run makes (from the speech).
// Throws kInvalidArgument (kModelIncompatible for a reference without a
// speaker decoder) naming the option at fault.
GenerationPlan plan_generation(const ModelPackManifest& manifest, bool has_speaker_decoder,
                               const GenerationOptions& options, int64_t take_frames);

// The checks of single options, as the plan runs them.
void check_steps(int64_t steps);  // 0 (default) .. kMaxSamplerSteps
void check_ddim_eta(double eta);
void check_guidance_scale(double scale);
void check_pin_radius(int64_t radius);
void check_threads(int threads);  // 0 (all cores) .. kMaxThreads
void check_seed_poses(const ModelPackManifest& manifest, const std::vector<float>& poses);
void check_reference_frame(const ModelPackManifest& manifest, bool has_speaker_decoder,
                           const std::vector<float>& bone_vectors);
// A pin's pose: pose_dim values, every bone finite, 1e-6 to
// kMaxDirectionLength long. `name` leads the message ("the pin at frame 12").
void check_pin_pose(const ModelPackManifest& manifest, const std::vector<float>& pose, const std::string& name);

// Threads a run with `threads` (0 = all cores) computes with.
int resolved_threads(int threads);

}  // namespace c2g2
