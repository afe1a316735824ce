// The audio encoder's first block (convolution, BatchNorm, LeakyReLU) and its
// second convolution as one autograd operation on the CPU. They see the full
// 16 kHz and 3.2 kHz rates, so libtorch's layer-by-layer passes over them were
// most of the encoder's time, and the encoder half of a diffusion training
// step. The result is the layers' own to float rounding, gradients included
// (tests/runtime/model/test_audio_front_end.cpp).
#pragma once

#include <torch/torch.h>

#include <functional>

namespace c2g2::model {

// B×L float32 waveform → the second convolution's output, B×32×frames. The
// BatchNorm normalises with the batch's statistics when it is training or
// `batch_statistics` is set, else with its running ones, and updates them
// (as torch::nn::BatchNorm1d does) only when training without
// `batch_statistics`.
// Sums a float64 tensor over every rank of a data-parallel run, in place.
using RankSum = std::function<void(torch::Tensor&)>;

// With `rank_sum` (data-parallel training) the batch statistics and their
// gradients are those of every rank's clips together (synchronised BatchNorm).
torch::Tensor audio_front_end(const torch::Tensor& wav, torch::nn::Conv1dImpl& first_conv,
                              torch::nn::BatchNorm1dImpl& norm, torch::nn::Conv1dImpl& second_conv,
                              bool batch_statistics, const RankSum* rank_sum = nullptr);

}  // namespace c2g2::model
