// The raw-waveform audio encoder (the code's WavEncoder): four strided Conv1d
// layers turn 36 267 samples at 16 kHz into 34 frames × 32 features.
#pragma once

#include <torch/torch.h>

#include <functional>

namespace c2g2::model {

struct AudioEncoderImpl : torch::nn::Module {
  AudioEncoderImpl();
  // B×L waveform → B×34×32. `after_third_block` receives the B×64×217
  // activation (diagnostics). `batch_statistics` normalises with the batch's
  // own mean/variance, as the official scripts do at sampling time because
  // they never switch the model to eval mode; the running statistics are not
  // touched, so the model stays immutable and shareable.
  torch::Tensor forward(const torch::Tensor& wav, torch::Tensor* after_third_block = nullptr,
                        bool batch_statistics = false);

  // Data-parallel training: sums a float64 tensor over every rank in place.
  // When set, the BatchNorm layers of a training-mode call normalise with the
  // statistics of every rank's clips together (synchronised BatchNorm), so
  // the ranks train what one process would on the whole batch.
  std::function<void(torch::Tensor&)> rank_sum;

  torch::nn::Sequential feat_extractor{nullptr};
};
TORCH_MODULE(AudioEncoder);

}  // namespace c2g2::model
