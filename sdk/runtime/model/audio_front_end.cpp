#include "model/audio_front_end.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "model/audio_front_end_kernels.h"

namespace c2g2::model {
namespace {

namespace k = kernels;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

float* floats(torch::Tensor& t) { return t.data_ptr<float>(); }
const float* floats(const torch::Tensor& t) { return t.data_ptr<float>(); }

// Per-clip partial sums (clips run in parallel) added up in double, per channel.
std::vector<double> channel_totals(const std::vector<double>& parts, int64_t clips, int64_t channels) {
  std::vector<double> totals(channels, 0.0);
  for (int64_t b = 0; b < clips; ++b)
    for (int64_t c = 0; c < channels; ++c) totals[c] += parts[b * channels + c];
  return totals;
}

torch::Tensor float_tensor(const std::vector<double>& values, double scale = 1.0) {
  torch::Tensor out = torch::empty({static_cast<int64_t>(values.size())});
  for (size_t i = 0; i < values.size(); ++i) floats(out)[i] = static_cast<float>(values[i] * scale);
  return out;
}

struct FrontEndFunction : torch::autograd::Function<FrontEndFunction> {
  // Returns the second convolution's output and the BatchNorm input's batch
  // mean and unbiased variance (for the running statistics; no gradient).
  // With `batch_stats` those normalise, else the running ones.
  static variable_list forward(AutogradContext* ctx, const torch::Tensor& wav_in, const torch::Tensor& w0,
                               const torch::Tensor& b0, const torch::Tensor& gamma, const torch::Tensor& beta,
                               const torch::Tensor& w1, const torch::Tensor& b1, const torch::Tensor& running_mean,
                               const torch::Tensor& running_var, bool batch_stats, double eps,
                               const RankSum* rank_sum) {
    const torch::Tensor wav = wav_in.contiguous();
    const int64_t clips = wav.size(0), samples = wav.size(1);
    const int64_t n0 = k::frames0(samples), n1 = k::frames1(samples);
    const torch::Tensor w0_taps = w0.detach().reshape({k::kChannels0, k::kTaps}).t().contiguous();   // [j][c]
    const torch::Tensor w1_taps = w1.detach().permute({2, 1, 0}).contiguous();                      // [j][c][o]
    torch::Tensor y0 = torch::empty({clips, n0, k::kChannels0});
    std::vector<double> sums(clips * k::kChannels0, 0.0), squares(clips * k::kChannels0, 0.0);
    at::parallel_for(0, clips, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b)
        k::first_conv_forward(floats(wav) + b * samples, samples, floats(w0_taps), floats(b0),
                              floats(y0) + b * n0 * k::kChannels0, &sums[b * k::kChannels0],
                              &squares[b * k::kChannels0]);
    });
    // Mean and biased variance in double: E[y²] − E[y]² in float loses the
    // variance when the mean is large.
    double count = static_cast<double>(clips * n0);
    std::vector<double> mean_values = channel_totals(sums, clips, k::kChannels0);
    std::vector<double> var_values = channel_totals(squares, clips, k::kChannels0);
    if (rank_sum && batch_stats) {  // every rank's totals
      std::vector<double> all = mean_values;
      all.insert(all.end(), var_values.begin(), var_values.end());
      all.push_back(count);
      torch::Tensor totals = torch::tensor(all, torch::kFloat64);
      (*rank_sum)(totals);
      const double* t = totals.data_ptr<double>();
      std::copy(t, t + k::kChannels0, mean_values.begin());
      std::copy(t + k::kChannels0, t + 2 * k::kChannels0, var_values.begin());
      count = t[2 * k::kChannels0];
    }
    for (int64_t c = 0; c < k::kChannels0; ++c) {
      mean_values[c] /= count;
      var_values[c] = std::max(0.0, var_values[c] / count - mean_values[c] * mean_values[c]);
    }
    const torch::Tensor batch_mean = float_tensor(mean_values);
    const torch::Tensor batch_var = float_tensor(var_values);
    const torch::Tensor mean = batch_stats ? batch_mean : running_mean.detach().contiguous();
    const torch::Tensor var = batch_stats ? batch_var : running_var.detach().contiguous();
    const torch::Tensor rstd = torch::rsqrt(var + eps);
    const torch::Tensor scale = (gamma.detach() * rstd).contiguous();
    const torch::Tensor shift = (beta.detach() - mean * scale).contiguous();
    torch::Tensor y1 = torch::empty({clips, k::kChannels1, n1});
    at::parallel_for(0, clips, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b)
        k::second_conv_forward(floats(y0) + b * n0 * k::kChannels0, samples, floats(scale), floats(shift),
                               floats(w1_taps), floats(b1), floats(y1) + b * k::kChannels1 * n1);
    });
    ctx->saved_data["wav"] = wav;
    ctx->saved_data["y0"] = y0;
    ctx->saved_data["w1"] = w1.detach();
    ctx->saved_data["gamma"] = gamma.detach().contiguous();
    ctx->saved_data["mean"] = mean;
    ctx->saved_data["rstd"] = rstd;
    ctx->saved_data["scale"] = scale;
    ctx->saved_data["shift"] = shift;
    ctx->saved_data["batch_stats"] = batch_stats;
    ctx->saved_data["count"] = count;
    ctx->saved_data["rank_sum"] = static_cast<int64_t>(reinterpret_cast<intptr_t>(batch_stats ? rank_sum : nullptr));
    torch::Tensor unbiased_var = float_tensor(var_values, count / std::max(1.0, count - 1.0));
    ctx->mark_non_differentiable({batch_mean, unbiased_var});
    return {y1, batch_mean, unbiased_var};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grad_outputs) {
    const torch::Tensor wav = ctx->saved_data["wav"].toTensor();
    const torch::Tensor y0 = ctx->saved_data["y0"].toTensor();
    const torch::Tensor w1_rows = ctx->saved_data["w1"].toTensor().permute({0, 2, 1}).contiguous();  // [o][j][c]
    const torch::Tensor gamma = ctx->saved_data["gamma"].toTensor();
    const torch::Tensor mean = ctx->saved_data["mean"].toTensor();
    const torch::Tensor rstd = ctx->saved_data["rstd"].toTensor();
    const torch::Tensor scale = ctx->saved_data["scale"].toTensor();
    const torch::Tensor shift = ctx->saved_data["shift"].toTensor();
    const bool batch_stats = ctx->saved_data["batch_stats"].toBool();
    const torch::Tensor gy1 = grad_outputs[0].contiguous();
    const int64_t clips = wav.size(0), samples = wav.size(1), n0 = y0.size(1), n1 = gy1.size(2);

    // The gradient at the BatchNorm's output lives only in this call: a buffer
    // kept per thread spares a fresh 32 MB (at batch 64) and its page faults.
    static thread_local std::vector<float> gz_buffer;
    gz_buffer.resize(static_cast<size_t>(y0.numel()));
    float* gz = gz_buffer.data();
    torch::Tensor gw1 = torch::zeros({clips, k::kChannels1, k::kWindow1});
    torch::Tensor gb1 = torch::zeros({clips, k::kChannels1});
    std::vector<double> gz_sums(clips * k::kChannels0, 0.0), gz_xhat_sums(clips * k::kChannels0, 0.0);
    at::parallel_for(0, clips, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b)
        k::second_conv_backward(floats(y0) + b * n0 * k::kChannels0, samples, floats(scale), floats(shift),
                                floats(mean), floats(rstd), floats(w1_rows), floats(gy1) + b * k::kChannels1 * n1,
                                gz + b * n0 * k::kChannels0, floats(gw1) + b * k::kChannels1 * k::kWindow1,
                                floats(gb1) + b * k::kChannels1, &gz_sums[b * k::kChannels0],
                                &gz_xhat_sums[b * k::kChannels0]);
    });
    const std::vector<double> beta_totals = channel_totals(gz_sums, clips, k::kChannels0);
    const std::vector<double> gamma_totals = channel_totals(gz_xhat_sums, clips, k::kChannels0);
    const torch::Tensor grad_beta = float_tensor(beta_totals);
    const torch::Tensor grad_gamma = float_tensor(gamma_totals);
    // With batch statistics the mean and variance depend on every frame too
    // (with a rank sum, every rank's frames).
    const double count = ctx->saved_data["count"].toDouble();
    torch::Tensor gz_mean = batch_stats ? grad_beta / count : torch::zeros({k::kChannels0});
    torch::Tensor gz_xhat_mean = batch_stats ? grad_gamma / count : torch::zeros({k::kChannels0});
    if (const auto* rank_sum = reinterpret_cast<const RankSum*>(
            static_cast<intptr_t>(ctx->saved_data["rank_sum"].toInt()))) {
      std::vector<double> all = beta_totals;
      all.insert(all.end(), gamma_totals.begin(), gamma_totals.end());
      torch::Tensor totals = torch::tensor(all, torch::kFloat64);
      (*rank_sum)(totals);
      gz_mean = (totals.slice(0, 0, k::kChannels0) / count).to(torch::kFloat32).contiguous();
      gz_xhat_mean = (totals.slice(0, k::kChannels0, 2 * k::kChannels0) / count).to(torch::kFloat32).contiguous();
    }

    torch::Tensor gw0 = torch::zeros({clips, k::kTaps, k::kChannels0});
    torch::Tensor gb0 = torch::zeros({clips, k::kChannels0});
    at::parallel_for(0, clips, 1, [&](int64_t begin, int64_t end) {
      for (int64_t b = begin; b < end; ++b)
        k::first_conv_backward(floats(wav) + b * samples, samples, floats(y0) + b * n0 * k::kChannels0,
                               gz + b * n0 * k::kChannels0, floats(mean), floats(rstd), floats(gamma),
                               floats(gz_mean), floats(gz_xhat_mean), floats(gw0) + b * k::kTaps * k::kChannels0,
                               floats(gb0) + b * k::kChannels0);
    });
    return {torch::Tensor(),
            gw0.sum(0).t().reshape({k::kChannels0, 1, k::kTaps}),
            gb0.sum(0),
            grad_gamma,
            grad_beta,
            gw1.sum(0).view({k::kChannels1, k::kTaps, k::kChannels0}).permute({0, 2, 1}).contiguous(),
            gb1.sum(0),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor(),
            torch::Tensor()};
  }
};

}  // namespace

torch::Tensor audio_front_end(const torch::Tensor& wav, torch::nn::Conv1dImpl& first_conv,
                              torch::nn::BatchNorm1dImpl& norm, torch::nn::Conv1dImpl& second_conv,
                              bool batch_statistics, const RankSum* rank_sum) {
  if (wav.dim() != 2 || wav.scalar_type() != torch::kFloat || !wav.device().is_cpu())
    fail(ErrorCode::kInvalidArgument, "audio encoder: expects a B×L float32 waveform on the CPU");
  const bool batch_stats = batch_statistics || norm.is_training();
  variable_list out = FrontEndFunction::apply(
      wav, first_conv.weight, first_conv.bias, norm.weight, norm.bias, second_conv.weight, second_conv.bias,
      norm.running_mean, norm.running_var, batch_stats, norm.options.eps(), rank_sum);
  if (norm.is_training() && !batch_statistics && norm.options.track_running_stats()) {
    torch::NoGradGuard no_grad;
    norm.num_batches_tracked += 1;
    const double factor = norm.options.momentum() ? *norm.options.momentum()
                                                  : 1.0 / norm.num_batches_tracked.item<double>();
    norm.running_mean.mul_(1.0 - factor).add_(out[1], factor);
    norm.running_var.mul_(1.0 - factor).add_(out[2], factor);
  }
  return out[0];
}

}  // namespace c2g2::model
