// `c2g2 eval`'s streamed rows: each clip's audio fed to a live stream
// (stream/gesture_stream.h) as a live source delivers it, in 20 ms chunks,
// with the hops run as they fall due, and the clip's frames read back.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <memory>

#include "engine/gesture_engine.h"
#include "stream/stream_plan.h"

namespace c2g2 {

constexpr int64_t kEvaluationChunkSamples = 320;  // 20 ms at 16 kHz

// `ground_truth`: N × F × D model-space clips (unit − the model's mean
// pose), `audio`: N × S 16 kHz samples covering F frames. Clip i streams
// with `options` at seed splitmix64(seed, i), as the model row's window
// does, and starts from its ground truth's first `seed_frames` frames.
// Returns the streamed clips, N × F × D model space; `clip_done` after each.
torch::Tensor stream_clips(const std::shared_ptr<const GestureModel>& model, const torch::Tensor& ground_truth,
                           const torch::Tensor& audio, const StreamOptions& options, uint64_t seed,
                           int64_t seed_frames, const std::function<void()>& clip_done);

}  // namespace c2g2
