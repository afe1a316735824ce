// One hop of a live stream (stream/gesture_stream.h): a 34-frame window that
// ends at the newest audio the hop may use, with the frames already emitted
// kept as known latents (repainting), its first 4 frames as the seed, and
// the rest sampled anew. Torch-free header; the sampling is window_sampler's.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sampler/generation_plan.h"

namespace c2g2::model {
struct ModelPack;
}

namespace c2g2::sampler {

class SamplerRun;

// The frames already emitted are kept as the latents they were sampled as,
// not re-encoded from their decoded poses: the VQ-VAE round trip is lossy, so
// re-encoding would change their codes and the decoder's view of the past.
struct RollingWindow {
  // The window's first frame in the stream (negative before it began): the
  // noise is anchored to frames (model::FrameAnchoredNoise), so that hops
  // agree where their windows overlap.
  int64_t first_frame = 0;
  // Frames [0, known) are final (emitted, or the rest pose before the stream
  // began); the rest hold the last hop's provisional guess, or the rest pose.
  // kWindowFrames × pose_dim, model space (unit − mean).
  std::vector<float> frames;
  int64_t known = 0;  // ≥ kSeedFrames
  // kWindowFrames × latent_dim: rows [0, known) are the known frames'
  // latents (RollingSampler::rest_latent() before the stream began).
  std::vector<float> latents;
  // Rows (≥ known) holding a keyframe's pose in `frames`: known too, with the
  // VQ-VAE encoder's latent of the window's frames, as offline pins are.
  std::vector<int64_t> keyframe_rows;
  std::vector<float> audio;  // kWindowSamples of 16 kHz speech, zero where there is none
  uint64_t seed = 0;         // the stream's: its draws, anchored to first_frame
};

struct RollingResult {
  std::vector<float> frames;   // kWindowFrames × pose_dim, decoded, model space
  std::vector<float> latents;  // kWindowFrames × latent_dim, the known rows as given
};

class RollingSampler {
 public:
  // `plan` is kept by reference and must outlive the sampler; every DDIM step
  // but the last runs `repaint_passes` times (RePaintTarget::passes).
  RollingSampler(const model::ModelPack& pack, const GenerationPlan& plan, int64_t repaint_passes);
  ~RollingSampler();
  RollingSampler(const RollingSampler&) = delete;
  RollingSampler& operator=(const RollingSampler&) = delete;

  int64_t latent_dim() const;
  // The latent of a frame of the rest (mean) pose: an all-rest window's
  // middle row.
  const std::vector<float>& rest_latent() const { return rest_latent_; }
  // The VQ-VAE encoder's latents (kWindowFrames × latent_dim) of a window of
  // kWindowFrames × pose_dim model-space frames.
  std::vector<float> encode(const std::vector<float>& frames) const;

  // `keep_going` is asked before every reverse step; false stops the hop
  // with ErrorCode::kCancelled.
  RollingResult sample(const RollingWindow& window, const std::function<bool()>& keep_going) const;
  // Several streams' windows (each its own first frame, known rows, speech
  // and seed's noise) in one network call a step, through this sampler's
  // predictor and plan: each result is what sample() gives for its window
  // (to the last bit with the fused float32 kernels, which compute every
  // sample's rows alike whatever the batch; to float rounding with oneDNN's).
  std::vector<RollingResult> sample_together(const std::vector<const RollingWindow*>& windows,
                                             const std::function<bool()>& keep_going) const;

  // Real-length output (the pack must have a speaker decoder): the real-length
  // bone vectors (kWindowFrames × pose_dim) of a sampled window's latents
  // (RollingResult::latents) with `reference` (one frame, pose_dim floats),
  // through speaker_decode (window_sampler.h), its bone lengths bounded.
  std::vector<float> decode_real_length(const std::vector<float>& latents, const std::vector<float>& reference,
                                        int64_t first_frame) const;
  // The pack's bone-length bound on real-length frames (n × pose_dim) again,
  // as takes apply it after blending windows, which can shorten a bone.
  std::vector<float> bound_real_length(const std::vector<float>& frames, const std::vector<float>& reference) const;

 private:
  const model::ModelPack& pack_;
  std::unique_ptr<SamplerRun> run_;
  int64_t repaint_passes_;
  std::vector<float> rest_latent_;
};

}  // namespace c2g2::sampler
