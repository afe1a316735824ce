// What a user controls when generating: sampler, steps, seed, seed poses,
// keyframe pins, speaker reference, the official scripts' train-mode quirks,
// progress.
// Torch-free: shared by the engine, the CLI and (later) the C ABI.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace c2g2 {

enum class SamplerKind { kDdpm, kDdim };

// A keyframe: the take passes exactly through `pose` (pose_dim unit direction
// vectors, mean pose not subtracted) at `frame`.
struct KeyframePin {
  int64_t frame = 0;
  std::vector<float> pose;
};

constexpr int64_t kDefaultPinRadius = 8;
constexpr int64_t kMaxPinRadius = 60;
constexpr double kMaxGuidanceScale = 100.0;

struct GenerationOptions {
  SamplerKind sampler = SamplerKind::kDdpm;
  // 0 = the pack's default. DDPM with S steps other than the pack's schedule
  // uses a fresh linear schedule of S steps (as the official 50-step runs do).
  int64_t steps = 0;
  double ddim_eta = 0.0;
  // Classifier-free guidance scale; empty = the pack's (manifest
  // diffusion.guidance_scale). 0 ignores the speech, 1 samples it plainly.
  std::optional<double> guidance_scale;
  uint64_t seed = 10;
  // The official scripts never call eval(): the audio encoder's BatchNorm then
  // uses batch statistics and the SRD refits its codebook to each batch.
  // Off by default (the intended behaviour); on reproduces the paper's runs.
  bool as_run = false;
  // 4 × pose_dim unit direction vectors (mean pose not subtracted) seeding the
  // first window; empty = the dataset mean pose.
  std::vector<float> seed_poses;
  // Keyframe pins, ascending by frame, one per frame. Frames within
  // `pin_radius` of a pin are regenerated (repainted) to lead into it.
  std::vector<KeyframePin> pins;
  int64_t pin_radius = kDefaultPinRadius;
  // pose_dim real-length bone vectors of the speaker (one frame); when given,
  // a real-length motion is produced as well by the speaker decoder.
  std::vector<float> reference_frame;
  // Intra-op threads; 0 = all hardware cores.
  int threads = 0;
  // Run the noise predictor through the fused inference kernels (same ε to
  // float rounding, several times faster) where the CPU has AVX-512; elsewhere,
  // and with false, the libtorch modules run it.
  bool fast_kernels = true;
  // (steps done, steps total) over the whole take; return false to cancel.
  std::function<bool(int64_t done, int64_t total)> progress;
};

}  // namespace c2g2
