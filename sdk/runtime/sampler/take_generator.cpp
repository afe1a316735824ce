#include "sampler/take_generator.h"

#include <algorithm>
#include <string>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "core/seed_mix.h"
#include "sampler/keyframe_pins.h"
#include "sampler/repaint_regions.h"
#include "sampler/take_layout.h"
#include "sampler/window_sampler.h"

namespace c2g2::sampler {
namespace {

torch::Tensor window_audio(const Waveform& audio, int64_t window) {
  std::vector<float> samples = window_samples(audio, window);
  return torch::from_blob(samples.data(), {1, static_cast<int64_t>(samples.size())}, torch::kFloat32).clone();
}

torch::Tensor initial_seed(const model::ModelPack& pack, const GenerationPlan& plan) {
  const auto& d = pack.dims;
  if (plan.seed_poses.empty()) return torch::zeros({d.seed_frames, d.pose_dim});  // the mean pose
  return torch::tensor(plan.seed_poses).view({d.seed_frames, d.pose_dim}) - pack.mean_dir_vec;
}

std::optional<torch::Tensor> reference(const model::ModelPack& pack, const GenerationPlan& plan) {
  if (plan.reference_frame.empty()) return std::nullopt;
  return torch::tensor(plan.reference_frame).view({1, pack.dims.pose_dim});
}

// Progress over all windows of a run, and cancellation.
// `offset` steps come before this part of the run, `total` over the whole run.
struct RunProgress {
  const ProgressFn& progress;
  int64_t steps_per_window, offset, total;
  StepHooks hooks_for(int64_t index) const {
    StepHooks h;
    if (progress)
      h.progress = [this, index](int64_t done, int64_t) {
        return progress(offset + index * steps_per_window + done, total);
      };
    return h;
  }
};

// Appends a window's frames to the take with the official cross-fade: the
// take's last 4 frames are replaced by a blend with the window's first 4.
void append_blended(std::vector<torch::Tensor>& pieces, torch::Tensor& tail, const torch::Tensor& window) {
  if (!tail.defined()) {
    pieces.push_back(window.slice(0, 0, kWindowFrames - kOverlapFrames));
  } else {
    torch::Tensor head = window.slice(0, 0, kOverlapFrames).clone();
    for (int64_t j = 0; j < kOverlapFrames; ++j)
      head[j] = tail[j] * crossfade_previous_weight(j) + head[j] * crossfade_new_weight(j);
    pieces.push_back(head);
    pieces.push_back(window.slice(0, kOverlapFrames, kWindowFrames - kOverlapFrames));
  }
  tail = window.slice(0, kWindowFrames - kOverlapFrames, kWindowFrames);
}

// Frames of a repaint: `regenerate` marks the frames the sampler makes anew;
// every other frame of `known` is ground truth.
struct RepaintResult {
  torch::Tensor out;      // known frames kept, regenerated ones decoded
  torch::Tensor decoded;  // the decoder's frames wherever a window was sampled, `known` elsewhere
  std::vector<torch::Tensor> window_latents;
  std::vector<int64_t> sampled_windows;
};

RepaintResult repaint_take(const SamplerRun& run, const Waveform& audio, const torch::Tensor& known,
                           const std::vector<bool>& regenerate, const RunProgress& progress) {
  const model::ModelPack& pack = run.pack();
  const auto& d = pack.dims;
  const int64_t windows = window_count(audio.size());
  const int64_t frames = known.size(0);
  const std::vector<int64_t> touched = windows_to_repaint(regenerate, windows);
  std::vector<float> known_flags(static_cast<size_t>(frames));
  for (size_t f = 0; f < known_flags.size(); ++f) known_flags[f] = regenerate[f] ? 0.f : 1.f;
  const torch::Tensor known_mask = torch::tensor(known_flags);
  RepaintResult result{known.clone(), known.clone(), std::vector<torch::Tensor>(windows), {}};
  torch::Tensor previous_raw;
  int64_t previous_window = -2;
  for (size_t i = 0; i < touched.size(); ++i) {
    const int64_t w = touched[i];
    const int64_t first = window_first_frame(w);
    torch::Tensor gt = result.out.slice(0, first, first + kWindowFrames).unsqueeze(0);
    RepaintTarget target;
    target.latent = pack.vqvae.ptr()->encode(gt);
    target.mask = known_mask.slice(0, first, first + kWindowFrames).view({kWindowFrames, 1}).expand({-1, d.latent_dim});
    // Window 0 keeps the take's own first frames as its seed; later windows
    // use the current (possibly regenerated) frames before them.
    torch::Tensor seed = result.out.slice(0, first, first + kSeedFrames);
    model::SeededNoise noise(window_noise_seed(run.plan().seed, w));
    const StepHooks hooks = progress.hooks_for(static_cast<int64_t>(i));
    WindowResult win = sample_window(run, window_audio(audio, w), seed, noise, &target, &hooks);
    torch::Tensor raw = win.dir_vec.squeeze(0);
    result.window_latents[w] = win.latent;
    for (int64_t j = 0; j < kWindowFrames; ++j) {
      const int64_t f = first + j;
      if (owning_window(f, windows) != w) continue;
      torch::Tensor value = raw[j];
      // Official cross-fade with the previous regenerated window's overlap.
      if (previous_window == w - 1 && j < kOverlapFrames)
        value = previous_raw[kWindowFrames - kOverlapFrames + j] * crossfade_previous_weight(j) +
                raw[j] * crossfade_new_weight(j);
      result.decoded[f] = value;
      if (regenerate[static_cast<size_t>(f)]) result.out[f] = value;
    }
    previous_raw = raw;
    previous_window = w;
    result.sampled_windows.push_back(w);
  }
  return result;
}

// Fades each kept frame within 4 frames of a regenerated one from the kept
// motion into the decoder's continuation, so no seam shows; pinned frames
// are not faded (apply_pins handles them).
void fade_into_kept(torch::Tensor& out, const RepaintResult& repaint, const torch::Tensor& kept,
                    const std::vector<bool>& regenerate, const std::vector<KeyframePin>& pins) {
  const int64_t frames = out.size(0);
  std::vector<bool> pinned(static_cast<size_t>(frames), false);
  for (const KeyframePin& pin : pins) pinned[static_cast<size_t>(pin.frame)] = true;
  for (int64_t f = 0; f < frames; ++f) {
    if (regenerate[static_cast<size_t>(f)] || pinned[static_cast<size_t>(f)]) continue;
    int64_t distance = kOverlapFrames + 1;
    for (int64_t g = std::max<int64_t>(0, f - kOverlapFrames); g <= std::min(frames - 1, f + kOverlapFrames); ++g)
      if (regenerate[static_cast<size_t>(g)]) distance = std::min(distance, std::abs(g - f));
    if (distance > kOverlapFrames) continue;
    const float w_decoded = static_cast<float>(kOverlapFrames + 1 - distance) / (kOverlapFrames + 1);
    out[f] = repaint.decoded[f] * w_decoded + kept[f] * (1 - w_decoded);
  }
}

// Real-length output for the whole take: window latents where sampled,
// otherwise the VQ-VAE latent of the take's frames.
torch::Tensor real_length_take(const model::ModelPack& pack, const torch::Tensor& take,
                               const std::vector<torch::Tensor>& window_latents, const torch::Tensor& ref,
                               const GenerationPlan& plan) {
  std::vector<torch::Tensor> pieces;
  torch::Tensor tail;
  for (int64_t w = 0; w < static_cast<int64_t>(window_latents.size()); ++w) {
    const int64_t first = window_first_frame(w);
    torch::Tensor latent = window_latents[w].defined()
                               ? window_latents[w]
                               : pack.vqvae.ptr()->encode(take.slice(0, first, first + kWindowFrames).unsqueeze(0));
    model::SeededNoise noise(window_noise_seed(plan.seed, w) ^ 0x5eed);
    append_blended(pieces, tail, speaker_decode(pack, latent, ref, plan.as_run, noise).squeeze(0));
  }
  pieces.push_back(tail);
  return bound_real_length(pack, torch::cat(pieces).unsqueeze(0), ref).squeeze(0);
}

// Regenerates the `regenerate` frames of `kept` with `pins` honoured: the
// repaint, the fades into kept frames, the exact hit at each pin.
TakeResult repaint_with_pins(const SamplerRun& run, const Waveform& audio, const torch::Tensor& kept,
                             const std::vector<bool>& regenerate, const std::vector<KeyframePin>& pins,
                             const RunProgress& progress) {
  const model::ModelPack& pack = run.pack();
  const auto ref = reference(pack, run.plan());
  RepaintResult repaint = repaint_take(run, audio, with_pins_written(kept, pins, pack.mean_dir_vec), regenerate, progress);
  TakeResult result;
  result.dir_vec = repaint.out;
  fade_into_kept(result.dir_vec, repaint, kept, regenerate, pins);
  apply_pins(result.dir_vec, repaint.decoded, regenerate, pins, run.plan().pin_radius, pack.mean_dir_vec);
  result.sampled_windows = repaint.sampled_windows;
  if (ref) result.real = real_length_take(pack, result.dir_vec, repaint.window_latents, *ref, run.plan());
  return result;
}

// The autoregressive take without pins.
TakeResult free_take(const SamplerRun& run, const Waveform& audio, bool with_real, const RunProgress& progress) {
  const model::ModelPack& pack = run.pack();
  const GenerationPlan& plan = run.plan();
  const int64_t windows = window_count(audio.size());
  const auto ref = with_real ? reference(pack, plan) : std::nullopt;
  torch::Tensor seed = initial_seed(pack, plan);
  std::vector<torch::Tensor> pieces, real_pieces;
  torch::Tensor tail, real_tail;
  TakeResult result;
  for (int64_t w = 0; w < windows; ++w) {
    model::SeededNoise noise(window_noise_seed(plan.seed, w));
    const StepHooks hooks = progress.hooks_for(w);
    WindowResult win = sample_window(run, window_audio(audio, w), seed, noise, nullptr, &hooks);
    torch::Tensor frames = win.dir_vec.squeeze(0);
    seed = frames.slice(0, kWindowFrames - kSeedFrames, kWindowFrames);  // raw, before blending
    append_blended(pieces, tail, frames);
    if (ref) append_blended(real_pieces, real_tail, speaker_decode(pack, win.latent, *ref, plan.as_run, noise).squeeze(0));
    result.sampled_windows.push_back(w);
  }
  pieces.push_back(tail);
  result.dir_vec = torch::cat(pieces);
  if (ref) {
    real_pieces.push_back(real_tail);
    result.real = bound_real_length(pack, torch::cat(real_pieces).unsqueeze(0), *ref).squeeze(0);
  }
  return result;
}

}  // namespace

uint64_t window_noise_seed(uint64_t seed, int64_t window) { return mix_seed(seed, static_cast<uint64_t>(window)); }

TakeResult generate_take(const model::ModelPack& pack, const Waveform& audio, const GenerationPlan& plan,
                         const ProgressFn& progress) {
  torch::NoGradGuard no_grad;
  const SamplerRun run(pack, plan);
  const int64_t windows = window_count(audio.size());
  if (plan.pins.empty()) return free_take(run, audio, true, RunProgress{progress, plan.steps, 0, windows * plan.steps});
  // A free take first, then the frames around each pin repainted into it.
  const std::vector<bool> regenerate = pin_regions(plan.pins, plan.pin_radius, plan.take_frames);
  const int64_t pin_windows = static_cast<int64_t>(windows_to_repaint(regenerate, windows).size());
  const int64_t total = (windows + pin_windows) * plan.steps;
  TakeResult free = free_take(run, audio, false, RunProgress{progress, plan.steps, 0, total});
  TakeResult pinned = repaint_with_pins(run, audio, free.dir_vec, regenerate, plan.pins,
                                        RunProgress{progress, plan.steps, windows * plan.steps, total});
  pinned.sampled_windows = free.sampled_windows;
  return pinned;
}

TakeResult inbetween_take(const model::ModelPack& pack, const Waveform& audio, const torch::Tensor& existing,
                          int64_t begin, int64_t end, const GenerationPlan& plan, const ProgressFn& progress) {
  torch::NoGradGuard no_grad;
  const auto& d = pack.dims;
  const int64_t frames = plan.take_frames;
  if (existing.dim() != 2 || existing.size(0) != frames || existing.size(1) != d.pose_dim)
    fail(ErrorCode::kInvalidArgument, "the kept motion has " + std::to_string(existing.size(0)) +
                                          " frames, but this audio makes a take of " + std::to_string(frames));
  if (begin < 0 || end > frames || begin >= end)
    fail(ErrorCode::kInvalidArgument, "interval " + std::to_string(begin) + ":" + std::to_string(end) +
                                          " is empty or outside the take's " + std::to_string(frames) + " frames");
  const SamplerRun run(pack, plan);
  const std::vector<KeyframePin> pins = pins_within(plan.pins, begin, end);
  const std::vector<bool> regenerate = interval_region(begin, end, pins, frames);
  const int64_t touched = static_cast<int64_t>(windows_to_repaint(regenerate, window_count(audio.size())).size());
  return repaint_with_pins(run, audio, existing, regenerate, pins,
                           RunProgress{progress, plan.steps, 0, touched * plan.steps});
}

}  // namespace c2g2::sampler
