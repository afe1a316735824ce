#include "sampler/take_generator.h"

#include <string>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "core/seed_mix.h"
#include "sampler/take_layout.h"
#include "sampler/window_sampler.h"

namespace c2g2::sampler {
namespace {

torch::Tensor window_audio(const Waveform& audio, int64_t window) {
  std::vector<float> samples = window_samples(audio, window);
  return torch::from_blob(samples.data(), {1, static_cast<int64_t>(samples.size())}, torch::kFloat32).clone();
}

torch::Tensor initial_seed(const model::ModelPack& pack, const GenerationOptions& options) {
  const auto& d = pack.dims;
  if (options.seed_poses.empty()) return torch::zeros({d.seed_frames, d.pose_dim});  // the mean pose
  if (static_cast<int64_t>(options.seed_poses.size()) != d.seed_frames * d.pose_dim)
    fail(ErrorCode::kInvalidArgument, "seed poses must be " + std::to_string(d.seed_frames) + " frames × " +
                                          std::to_string(d.pose_dim) + " values, got " +
                                          std::to_string(options.seed_poses.size()));
  torch::Tensor unit = torch::tensor(options.seed_poses).view({d.seed_frames, d.pose_dim});
  if (!torch::isfinite(unit).all().item<bool>()) fail(ErrorCode::kInvalidArgument, "seed poses contain NaN or Inf");
  return unit - pack.mean_dir_vec;
}

std::optional<torch::Tensor> reference(const model::ModelPack& pack, const GenerationOptions& options) {
  if (options.reference_frame.empty()) return std::nullopt;
  if (!pack.srd)
    fail(ErrorCode::kInvalidArgument, "real-length output needs a speaker decoder, and model pack '" +
                                          pack.manifest.name + "' has none");
  if (static_cast<int64_t>(options.reference_frame.size()) != pack.dims.pose_dim)
    fail(ErrorCode::kInvalidArgument, "the reference frame must have " + std::to_string(pack.dims.pose_dim) +
                                          " values, got " + std::to_string(options.reference_frame.size()));
  torch::Tensor ref = torch::tensor(options.reference_frame).view({1, pack.dims.pose_dim});
  if (!torch::isfinite(ref).all().item<bool>()) fail(ErrorCode::kInvalidArgument, "the reference frame contains NaN or Inf");
  return ref;
}

// Progress over all windows of a run, and cancellation.
struct RunProgress {
  const GenerationOptions& options;
  int64_t steps_per_window, windows;
  StepHooks hooks_for(int64_t index) const {
    StepHooks h;
    if (options.progress)
      h.progress = [this, index](int64_t done, int64_t) {
        return options.progress(index * steps_per_window + done, windows * steps_per_window);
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

void check_audio(const Waveform& audio) {
  if (audio.sample_rate != kSpeechSampleRate)
    fail(ErrorCode::kInvalidArgument, "audio must be 16 kHz mono (got " + std::to_string(audio.sample_rate) + " Hz)");
  if (audio.samples.empty()) fail(ErrorCode::kInvalidArgument, "audio is empty");
}

}  // namespace

uint64_t window_noise_seed(uint64_t seed, int64_t window) { return mix_seed(seed, static_cast<uint64_t>(window)); }

TakeResult generate_take(const model::ModelPack& pack, const Waveform& audio, const GenerationOptions& options) {
  torch::NoGradGuard no_grad;
  check_audio(audio);
  const int64_t windows = window_count(audio.size());
  const auto ref = reference(pack, options);
  const RunProgress progress{options, sampler_steps(pack, options), windows};
  torch::Tensor seed = initial_seed(pack, options);
  const auto fast = make_fast_predictor(pack, options);
  std::vector<torch::Tensor> pieces, real_pieces;
  torch::Tensor tail, real_tail;
  TakeResult result;
  for (int64_t w = 0; w < windows; ++w) {
    model::SeededNoise noise(window_noise_seed(options.seed, w));
    const StepHooks hooks = progress.hooks_for(w);
    WindowResult win = sample_window(pack, window_audio(audio, w), seed, options, noise, fast.get(), nullptr, &hooks);
    torch::Tensor frames = win.dir_vec.squeeze(0);
    seed = frames.slice(0, kWindowFrames - kSeedFrames, kWindowFrames);  // raw, before blending
    append_blended(pieces, tail, frames);
    if (ref) append_blended(real_pieces, real_tail, speaker_decode(pack, win.latent, *ref, options.as_run, noise).squeeze(0));
    result.sampled_windows.push_back(w);
  }
  pieces.push_back(tail);
  result.dir_vec = torch::cat(pieces);
  if (ref) {
    real_pieces.push_back(real_tail);
    result.real = torch::cat(real_pieces);
  }
  return result;
}

TakeResult inbetween_take(const model::ModelPack& pack, const Waveform& audio, const torch::Tensor& existing,
                          int64_t begin, int64_t end, const GenerationOptions& options) {
  torch::NoGradGuard no_grad;
  check_audio(audio);
  const auto& d = pack.dims;
  const int64_t windows = window_count(audio.size());
  const int64_t frames = take_frame_count(windows);
  if (existing.dim() != 2 || existing.size(0) != frames || existing.size(1) != d.pose_dim)
    fail(ErrorCode::kInvalidArgument, "the kept motion has " + std::to_string(existing.size(0)) +
                                          " frames, but this audio makes a take of " + std::to_string(frames));
  if (begin < 0 || end > frames || begin >= end)
    fail(ErrorCode::kInvalidArgument, "interval " + std::to_string(begin) + ":" + std::to_string(end) +
                                          " is empty or outside the take's " + std::to_string(frames) + " frames");
  const auto ref = reference(pack, options);
  const std::vector<int64_t> touched = windows_touching(begin, end, windows);
  const RunProgress progress{options, sampler_steps(pack, options), static_cast<int64_t>(touched.size())};

  torch::Tensor known = torch::ones({frames});
  known.slice(0, begin, end).zero_();
  torch::Tensor out = existing.clone();
  torch::Tensor decoded_whole = existing.clone();  // the decoder's version of every regenerated frame
  torch::Tensor previous_raw;
  int64_t previous_window = -2;
  const auto fast = make_fast_predictor(pack, options);
  TakeResult result;
  std::vector<torch::Tensor> window_latents(windows);
  for (size_t i = 0; i < touched.size(); ++i) {
    const int64_t w = touched[i];
    const int64_t first = window_first_frame(w);
    torch::Tensor gt = out.slice(0, first, first + kWindowFrames).unsqueeze(0);
    RepaintTarget target;
    target.latent = pack.vqvae.ptr()->encode(gt);
    target.mask = known.slice(0, first, first + kWindowFrames).view({kWindowFrames, 1}).expand({-1, d.latent_dim});
    // Window 0 keeps the take's own first frames as its seed; later windows
    // use the current (possibly regenerated) frames before them.
    torch::Tensor seed = out.slice(0, first, first + kSeedFrames);
    model::SeededNoise noise(window_noise_seed(options.seed, w));
    const StepHooks hooks = progress.hooks_for(static_cast<int64_t>(i));
    WindowResult win = sample_window(pack, window_audio(audio, w), seed, options, noise, fast.get(), &target, &hooks);
    torch::Tensor raw = win.dir_vec.squeeze(0);
    window_latents[w] = win.latent;
    for (int64_t j = 0; j < kWindowFrames; ++j) {
      const int64_t f = first + j;
      if (owning_window(f, windows) != w) continue;
      torch::Tensor value = raw[j];
      // Official cross-fade with the previous regenerated window's overlap.
      if (previous_window == w - 1 && j < kOverlapFrames)
        value = previous_raw[kWindowFrames - kOverlapFrames + j] * crossfade_previous_weight(j) +
                raw[j] * crossfade_new_weight(j);
      decoded_whole[f] = value;
      if (known[f].item<float>() == 0.f) out[f] = value;
    }
    previous_raw = raw;
    previous_window = w;
    result.sampled_windows.push_back(w);
  }
  // Fade from the kept motion into the decoder's frames over 4 frames on
  // each side of the interval.
  for (int64_t k = 1; k <= kOverlapFrames; ++k) {
    const float w_decoded = static_cast<float>(kOverlapFrames + 1 - k) / (kOverlapFrames + 1);
    for (int64_t f : {begin - k, end - 1 + k})
      if (f >= 0 && f < frames) out[f] = decoded_whole[f] * w_decoded + existing[f] * (1 - w_decoded);
  }
  result.dir_vec = out;
  if (ref) {
    // Real-length output for the whole take: window latents where sampled,
    // otherwise the VQ-VAE latent of the kept frames.
    std::vector<torch::Tensor> pieces;
    torch::Tensor tail;
    for (int64_t w = 0; w < windows; ++w) {
      const int64_t first = window_first_frame(w);
      torch::Tensor latent = window_latents[w].defined()
                                 ? window_latents[w]
                                 : pack.vqvae.ptr()->encode(out.slice(0, first, first + kWindowFrames).unsqueeze(0));
      model::SeededNoise noise(window_noise_seed(options.seed, w) ^ 0x5eed);
      append_blended(pieces, tail, speaker_decode(pack, latent, *ref, options.as_run, noise).squeeze(0));
    }
    pieces.push_back(tail);
    result.real = torch::cat(pieces);
  }
  return result;
}

}  // namespace c2g2::sampler
