// Takes of any length: the official autoregressive long mode (34-frame
// windows every 30 frames, seeded by the previous window's last 4 raw frames,
// 4-frame cross-fade) and in-betweening of any frame interval of an existing
// take by repainting only the windows the interval touches.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <optional>

#include "audio/waveform.h"
#include "model/model_pack.h"
#include "sampler/generation_plan.h"

namespace c2g2::sampler {

struct TakeResult {
  torch::Tensor dir_vec;                // F×D, model space (unit − mean)
  std::optional<torch::Tensor> real;    // F×D real-length, when a reference frame was given
  std::vector<int64_t> sampled_windows; // the windows that were (re)generated
};

// (steps done, steps total) over the whole run; return false to cancel.
using ProgressFn = std::function<bool(int64_t done, int64_t total)>;

// `audio` is 16 kHz mono speech whose take has plan.take_frames frames.
TakeResult generate_take(const model::ModelPack& pack, const Waveform& audio, const GenerationPlan& plan,
                         const ProgressFn& progress);

// Regenerates frames [begin, end) of `existing` (F×D model space, the take of
// this audio) with the frames outside kept: each touched window is repainted
// with the known frames as ground truth. Frames outside the interval are
// returned unchanged except the 4 on each side, which fade from the kept
// motion into the decoder's continuation to avoid a seam.
// The plan's pins outside [begin, end) are ignored.
TakeResult inbetween_take(const model::ModelPack& pack, const Waveform& audio, const torch::Tensor& existing,
                          int64_t begin, int64_t end, const GenerationPlan& plan, const ProgressFn& progress);

// splitmix64 of (seed, window): independent, reproducible noise per window, so
// regenerating one window does not depend on the others.
uint64_t window_noise_seed(uint64_t seed, int64_t window);

}  // namespace c2g2::sampler
