#include "model/quantizer.h"

#include <cmath>

#include "core/error.h"

namespace c2g2::model {

QuantizerImpl::QuantizerImpl(int64_t size, int64_t dim) : codebook_size(size), code_dim(dim) {
  codebook = register_buffer("codebook", torch::zeros({size, dim}));
}

void QuantizerImpl::reset_training_state() {
  initialised_ = false;
  code_sum_ = torch::Tensor();
  code_count_ = torch::Tensor();
}

void QuantizerImpl::adopt_codebook() {
  code_sum_ = codebook.clone();
  code_count_ = torch::ones({codebook_size}, codebook.options());
  initialised_ = true;
}

void QuantizerImpl::restore_training_state(const torch::Tensor& code_sum, const torch::Tensor& code_count) {
  if (code_sum.sizes() != codebook.sizes() || code_count.numel() != codebook_size)
    fail(ErrorCode::kModelIncompatible, "quantiser state: EMA statistics do not match the codebook");
  code_sum_ = code_sum.clone();
  code_count_ = code_count.reshape({codebook_size}).clone();
  initialised_ = true;
}

torch::Tensor QuantizerImpl::tile(const torch::Tensor& rows, NoiseSource* noise) const {
  const int64_t n = rows.size(0);
  if (n >= codebook_size) return rows;
  if (!noise) fail(ErrorCode::kInternal, "quantiser reset needs a noise source for batches under the codebook size");
  const int64_t repeats = (codebook_size + n - 1) / n;
  torch::Tensor out = rows.repeat({repeats, 1});
  const double std = 0.01 / std::sqrt(static_cast<double>(code_dim));
  return out + noise->randn(out.sizes()).to(out.options()) * std;
}

void QuantizerImpl::initialise(const torch::Tensor& rows, NoiseSource* noise) {
  codebook.copy_(tile(rows, noise).slice(0, 0, codebook_size));
  adopt_codebook();
}

torch::Tensor QuantizerImpl::nearest_codes(const torch::Tensor& rows) const {
  // Σx² − 2·x·Cᵀ + ΣC², added in the reference's order (ties → first index).
  torch::Tensor distance = rows.pow(2).sum(-1, true) - 2 * torch::matmul(rows, codebook.t()) +
                           codebook.pow(2).sum(-1).unsqueeze(0);
  return std::get<1>(distance.min(-1));
}

torch::Tensor QuantizerImpl::dequantize(const torch::Tensor& code_idx) const {
  return torch::embedding(codebook, code_idx);
}

torch::Tensor code_perplexity(const torch::Tensor& counts) {
  torch::Tensor p = counts / counts.sum();
  return torch::exp(-(p * torch::log(p + 1e-7)).sum());
}

torch::Tensor QuantizerImpl::update(const torch::Tensor& rows, const torch::Tensor& code_idx, NoiseSource* noise) {
  const int64_t n = rows.size(0);
  torch::Tensor onehot = torch::zeros({codebook_size, n}, rows.options());
  onehot.scatter_(0, code_idx.view({1, n}), 1.0);
  torch::Tensor batch_sum = torch::matmul(onehot, rows);
  torch::Tensor batch_count = onehot.sum(-1);
  torch::Tensor candidates = tile(rows, noise).slice(0, 0, codebook_size);
  // Separate multiplies and adds: codes chosen once sit exactly on
  // the 1.0 usage threshold, and a fused update would move them off it.
  const double keep = 1.0 - mu;
  code_sum_ = code_sum_ * mu + batch_sum * keep;
  code_count_ = code_count_ * mu + batch_count * keep;
  torch::Tensor usage = (code_count_.view({codebook_size, 1}) >= 1.0).to(codebook.scalar_type());
  torch::Tensor centres = code_sum_.view({codebook_size, code_dim}) / code_count_.view({codebook_size, 1});
  codebook.copy_(usage * centres + (1 - usage) * candidates);
  return code_perplexity(batch_count);
}

QuantizeResult QuantizerImpl::forward(const torch::Tensor& z, NoiseSource* noise) {
  std::vector<int64_t> sizes = z.sizes().vec();
  torch::Tensor rows = z.reshape({-1, code_dim});
  QuantizeResult r;
  const bool gathered = is_training() && gather_rows;
  torch::Tensor all_rows;  // the global batch's rows in data-parallel training
  if (is_training()) {
    torch::NoGradGuard no_grad;
    all_rows = gathered ? gather_rows(rows.detach()) : rows.detach();
  }
  if (is_training() && !initialised_) {
    torch::NoGradGuard no_grad;
    initialise(all_rows, noise);
  }
  torch::Tensor idx;
  torch::Tensor selected;
  {
    torch::NoGradGuard no_grad;
    idx = nearest_codes(rows.detach());
    selected = dequantize(idx);
  }
  if (is_training()) {
    torch::NoGradGuard no_grad;
    r.perplexity = update(all_rows, gathered ? gather_rows(idx) : idx, noise);
  } else {
    const auto options = torch::TensorOptions().device(idx.device());
    torch::Tensor counts =
        torch::zeros({codebook_size}, options).scatter_add_(0, idx, torch::ones({idx.size(0)}, options));
    r.perplexity = code_perplexity(counts);
  }
  r.commit_loss = torch::mse_loss(rows, selected);
  r.quantized = (rows + (selected - rows).detach()).reshape(sizes);
  sizes.pop_back();
  r.code_idx = idx.reshape(sizes);
  return r;
}

}  // namespace c2g2::model
