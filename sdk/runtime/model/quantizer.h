// QuantizeEMAReset: nearest-code quantisation with an EMA-updated codebook
// whose dead codes are reset to batch rows. Only `codebook` is a buffer (in
// checkpoints); the EMA statistics and the initialised flag are not saved, so
// the first training-mode call after loading re-initialises from the batch,
// exactly like the official module.
#pragma once

#include <torch/torch.h>

#include <functional>

#include "model/noise_source.h"

namespace c2g2::model {

struct QuantizeResult {
  torch::Tensor quantized;    // B×T×d, straight-through: z + sg(codebook[idx] − z)
  torch::Tensor code_idx;     // B×T int64
  torch::Tensor commit_loss;  // scalar MSE(z, sg(codebook[idx]))
  torch::Tensor perplexity;   // scalar, from this batch's code histogram
};

struct QuantizerImpl : torch::nn::Module {
  QuantizerImpl(int64_t codebook_size, int64_t code_dim);

  // In training mode this also initialises (first call) and updates the
  // codebook; `noise` supplies the reset-candidate jitter when the batch has
  // fewer rows than codes.
  QuantizeResult forward(const torch::Tensor& z, NoiseSource* noise = nullptr);
  torch::Tensor nearest_codes(const torch::Tensor& rows) const;  // N×d → N
  torch::Tensor dequantize(const torch::Tensor& code_idx) const;

  bool initialised() const { return initialised_; }
  const torch::Tensor& code_sum() const { return code_sum_; }
  const torch::Tensor& code_count() const { return code_count_; }
  // Forget the EMA state, as a freshly loaded official module would.
  void reset_training_state();
  // Treat the current codebook as the EMA state of a trained quantiser
  // (code_sum = codebook, code_count = 1), so training continues from it
  // instead of re-initialising from the next batch.
  void adopt_codebook();
  // Continue from saved EMA statistics (a training checkpoint).
  void restore_training_state(const torch::Tensor& code_sum, const torch::Tensor& code_count);

  // Data-parallel training: every rank's rows (N×d, or the N code indices)
  // in rank order, concatenated. When set, training-mode calls initialise and
  // update the codebook from the whole global batch, so that every rank's
  // codebook is the same and equals one process's on that batch.
  std::function<torch::Tensor(const torch::Tensor&)> gather_rows;

  torch::Tensor codebook;
  int64_t codebook_size, code_dim;
  double mu = 0.9;

 private:
  torch::Tensor tile(const torch::Tensor& rows, NoiseSource* noise) const;
  void initialise(const torch::Tensor& rows, NoiseSource* noise);
  torch::Tensor update(const torch::Tensor& rows, const torch::Tensor& code_idx, NoiseSource* noise);

  torch::Tensor code_sum_, code_count_;
  bool initialised_ = false;
};
TORCH_MODULE(Quantizer);

// exp(−Σ p·log(p + 1e-7)) of a per-code count vector.
torch::Tensor code_perplexity(const torch::Tensor& counts);

}  // namespace c2g2::model
