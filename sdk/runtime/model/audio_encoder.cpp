#include "model/audio_encoder.h"

#include "model/audio_front_end.h"
#include "model/audio_front_end_kernels.h"

namespace c2g2::model {

AudioEncoderImpl::AudioEncoderImpl() {
  using torch::nn::BatchNorm1d;
  using torch::nn::Conv1d;
  using torch::nn::Conv1dOptions;
  namespace k = kernels;  // the first block and second convolution are the fused front end's
  auto lrelu = [] { return torch::nn::LeakyReLU(torch::nn::LeakyReLUOptions().negative_slope(k::kLeakySlope)); };
  feat_extractor = register_module(
      "feat_extractor",
      torch::nn::Sequential(
          Conv1d(Conv1dOptions(1, k::kChannels0, k::kTaps).stride(k::kStride0).padding(k::kPadding0)),
          BatchNorm1d(k::kChannels0), lrelu(),
          Conv1d(Conv1dOptions(k::kChannels0, k::kChannels1, k::kTaps).stride(k::kStride1)),
          BatchNorm1d(k::kChannels1), lrelu(),
          Conv1d(Conv1dOptions(k::kChannels1, 64, 15).stride(6)), BatchNorm1d(64), lrelu(),
          Conv1d(Conv1dOptions(64, 32, 15).stride(6))));
}

torch::Tensor AudioEncoderImpl::forward(const torch::Tensor& wav, torch::Tensor* after_third_block,
                                        bool batch_statistics) {
  // Layers 0-3 (first block, second convolution) as one operation.
  torch::Tensor h = audio_front_end(wav, *feat_extractor->ptr(0)->as<torch::nn::Conv1dImpl>(),
                                    *feat_extractor->ptr(1)->as<torch::nn::BatchNorm1dImpl>(),
                                    *feat_extractor->ptr(3)->as<torch::nn::Conv1dImpl>(), batch_statistics);
  constexpr size_t kAfterFrontEnd = 4;
  const size_t last = feat_extractor->size() - 1;
  for (size_t i = kAfterFrontEnd; i <= last; ++i) {
    torch::nn::AnyModule& layer = *(feat_extractor->begin() + static_cast<std::ptrdiff_t>(i));
    if (i == last && after_third_block) *after_third_block = h;
    auto* bn = layer.ptr()->as<torch::nn::BatchNorm1dImpl>();
    if (bn && batch_statistics)
      h = torch::batch_norm(h, bn->weight, bn->bias, {}, {}, /*training=*/true, bn->options.momentum().value(),
                            bn->options.eps(), /*cudnn_enabled=*/false);
    else
      h = layer.forward(h);
  }
  return h.transpose(1, 2);
}

}  // namespace c2g2::model
