// The raw-waveform audio encoder (the code's WavEncoder): four strided Conv1d
// layers turn 36 267 samples at 16 kHz into 34 frames × 32 features.
#pragma once

#include <torch/torch.h>

namespace c2g2::model {

struct AudioEncoderImpl : torch::nn::Module {
  AudioEncoderImpl();
  // B×L waveform → B×34×32. `after_third_block` receives the B×64×217
  // activation (diagnostics).
  torch::Tensor forward(const torch::Tensor& wav, torch::Tensor* after_third_block = nullptr);

  torch::nn::Sequential feat_extractor{nullptr};
};
TORCH_MODULE(AudioEncoder);

}  // namespace c2g2::model
