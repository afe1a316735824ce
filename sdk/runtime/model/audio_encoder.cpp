#include "model/audio_encoder.h"

#include "core/error.h"
#include "model/audio_front_end.h"
#include "model/audio_front_end_kernels.h"

namespace c2g2::model {
namespace {

// A sum over the ranks whose gradient is the sum of the ranks' gradients.
struct RankSumFunction : torch::autograd::Function<RankSumFunction> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, const RankSum* sum) {
    ctx->saved_data["sum"] = static_cast<int64_t>(reinterpret_cast<intptr_t>(sum));
    torch::Tensor out = x.detach().clone();
    (*sum)(out);
    return out;
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const auto* sum = reinterpret_cast<const RankSum*>(static_cast<intptr_t>(ctx->saved_data["sum"].toInt()));
    torch::Tensor g = grads[0].contiguous().clone();
    (*sum)(g);
    return {g, torch::Tensor()};
  }
};

// BatchNorm1d in training mode over every rank's batch: the statistics in
// float64 from the ranks' summed totals, the running ones updated as
// torch::nn::BatchNorm1d does.
torch::Tensor synchronised_batch_norm(const torch::Tensor& x, torch::nn::BatchNorm1dImpl& bn, const RankSum& sum) {
  const torch::Tensor xd = x.to(torch::kFloat64);
  torch::Tensor count = torch::tensor({static_cast<double>(x.size(0) * x.size(2))}, torch::kFloat64);
  sum(count);
  const double n = count.item<double>();
  const torch::Tensor mean = RankSumFunction::apply(xd.sum(std::vector<int64_t>{0, 2}), &sum) / n;
  const torch::Tensor centred = xd - mean.view({1, -1, 1});
  const torch::Tensor var = RankSumFunction::apply(centred.pow(2).sum(std::vector<int64_t>{0, 2}), &sum) / n;
  const torch::Tensor normalised = (centred * torch::rsqrt(var + bn.options.eps()).view({1, -1, 1})).to(x.scalar_type());
  {
    torch::NoGradGuard no_grad;
    bn.num_batches_tracked += 1;
    const double factor =
        bn.options.momentum() ? *bn.options.momentum() : 1.0 / bn.num_batches_tracked.item<double>();
    const auto type = bn.running_mean.scalar_type();
    bn.running_mean.mul_(1.0 - factor).add_(mean.detach().to(type), factor);
    bn.running_var.mul_(1.0 - factor).add_((var.detach() * (n / std::max(1.0, n - 1.0))).to(type), factor);
  }
  return normalised * bn.weight.view({1, -1, 1}) + bn.bias.view({1, -1, 1});
}

}  // namespace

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
  // Layers 0-3 (first block, second convolution) as one operation where its
  // kernels apply (float32 on the CPU); other types and devices (float64 or
  // GPU training) run them through libtorch's layers as the rest.
  const torch::Tensor& weight = feat_extractor->ptr(0)->as<torch::nn::Conv1dImpl>()->weight;
  if (wav.dim() != 2 || wav.scalar_type() != weight.scalar_type() || wav.device() != weight.device())
    fail(ErrorCode::kInvalidArgument, std::string("audio encoder: expects a B×L ") +
                                          (weight.scalar_type() == torch::kDouble ? "float64" : "float32") +
                                          " waveform on " + (weight.device().is_cpu() ? "the CPU" : weight.device().str()) +
                                          " (its weights' type and device)");
  const bool fused = wav.scalar_type() == torch::kFloat && wav.device().is_cpu();
  torch::Tensor h = wav.unsqueeze(1);
  size_t first = 0;
  if (fused) {
    h = audio_front_end(wav, *feat_extractor->ptr(0)->as<torch::nn::Conv1dImpl>(),
                        *feat_extractor->ptr(1)->as<torch::nn::BatchNorm1dImpl>(),
                        *feat_extractor->ptr(3)->as<torch::nn::Conv1dImpl>(), batch_statistics,
                        rank_sum && is_training() ? &rank_sum : nullptr);
    first = 4;  // after the front end's layers
  }
  const size_t last = feat_extractor->size() - 1;
  for (size_t i = first; i <= last; ++i) {
    torch::nn::AnyModule& layer = *(feat_extractor->begin() + static_cast<std::ptrdiff_t>(i));
    if (i == last && after_third_block) *after_third_block = h;
    auto* bn = layer.ptr()->as<torch::nn::BatchNorm1dImpl>();
    if (bn && rank_sum && is_training() && !batch_statistics)
      h = synchronised_batch_norm(h, *bn, rank_sum);
    else if (bn && batch_statistics)
      h = torch::batch_norm(h, bn->weight, bn->bias, {}, {}, /*training=*/true, bn->options.momentum().value(),
                            bn->options.eps(), /*cudnn_enabled=*/false);
    else
      h = layer.forward(h);
  }
  return h.transpose(1, 2);
}

}  // namespace c2g2::model
