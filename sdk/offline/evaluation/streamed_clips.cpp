#include "evaluation/streamed_clips.h"

#include <algorithm>
#include <string>
#include <vector>

#include "audio/waveform.h"
#include "core/error.h"
#include "core/seed_mix.h"
#include "stream/gesture_stream.h"

namespace c2g2 {

torch::Tensor stream_clips(const std::shared_ptr<const GestureModel>& model, const torch::Tensor& ground_truth,
                           const torch::Tensor& audio, const StreamOptions& options, uint64_t seed,
                           int64_t seed_frames, const std::function<void()>& clip_done) {
  const int64_t n = ground_truth.size(0), frames = ground_truth.size(1), pose_dim = ground_truth.size(2);
  const torch::Tensor mean = torch::tensor(model->manifest().mean_dir_vec).view({1, 1, -1});
  const torch::Tensor truth = (ground_truth + mean).contiguous();  // unit direction vectors
  const torch::Tensor speech = audio.contiguous();
  const int64_t samples = speech.size(1);
  torch::Tensor streamed = torch::empty({n, frames, pose_dim});
  for (int64_t i = 0; i < n; ++i) {
    StreamOptions at = options;
    at.seed = mix_seed(seed, static_cast<uint64_t>(i));
    GestureStream stream(model, at);
    // The model row seeds each window with the ground truth's first frames;
    // the stream starts from the same frames (start_from), which read back
    // as given and seed its first window as they seed the model row's.
    const float* clip_truth = truth[i].data_ptr<float>();
    stream.start_from(std::vector<float>(clip_truth, clip_truth + seed_frames * pose_dim));
    const float* clip_speech = speech[i].data_ptr<float>();
    for (int64_t from = 0; from < samples; from += kEvaluationChunkSamples) {
      stream.push(clip_speech + from, std::min(kEvaluationChunkSamples, samples - from), kSpeechSampleRate, 1);
      stream.process();
    }
    stream.end_speech();
    while (!stream.finished()) stream.process();
    // A clip's 36 267 samples reach a third of a sample into a 35th frame,
    // which the stream emits too: the clip's own frames are the first F.
    if (stream.frames_ready() < frames)
      fail(ErrorCode::kInternal, "eval: a clip's stream gave " + std::to_string(stream.frames_ready()) +
                                     " frames, its ground truth has " + std::to_string(frames));
    float* row = streamed[i].data_ptr<float>();
    for (int64_t f = 0; f < frames; ++f) stream.read_frame(f, row + f * pose_dim);
    if (clip_done) clip_done();
  }
  return streamed - mean;
}

}  // namespace c2g2
