// An inference-only twin of model::NoisePredictorImpl for the samplers' inner
// loop. It packs the weights once, keeps every activation preallocated, runs
// fused float32 kernels (AVX-512 or AVX2 where the CPU has it) on a small
// thread team, and computes the context part of the first Linear once per
// context instead of once per step. Its ε matches the libtorch module to
// float rounding (checked to 1e-5 against the official tensors), and does not
// depend on the thread count. One call at a time: the buffers are the
// object's own.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sampler/kernels/aligned_buffer.h"
#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/packed_linear.h"
#include "sampler/kernels/thread_team.h"

namespace c2g2::model {
struct NoisePredictorImpl;
}

namespace c2g2::sampler {

struct FastNoisePredictorOptions {
  // Threads per evaluation, the caller's included; 0 = the hardware's.
  int threads = 0;
  // The most the kernels may use: the fastest set at or below it that the CPU
  // runs is taken (a lower cap: tests, diagnostics, comparisons).
  kernels::Isa isa = kernels::Isa::kAvx512;
};

class FastNoisePredictor {
 public:
  // Copies what it needs from `net`, which may be destroyed afterwards.
  explicit FastNoisePredictor(const model::NoisePredictorImpl& net, const FastNoisePredictorOptions& options = {});
  ~FastNoisePredictor();
  FastNoisePredictor(const FastNoisePredictor&) = delete;
  FastNoisePredictor& operator=(const FastNoisePredictor&) = delete;

  int64_t frames() const { return frames_; }
  int64_t latent_dim() const { return latent_; }
  int64_t context_dim() const { return context_; }
  int threads() const { return team_.size(); }
  const char* kernel_name() const { return kernels_.name; }

  // Conditions the following calls on `context` (samples × T × C floats):
  // precomputes context·W_cᵀ + bias + positional table and sizes the buffers.
  void prepare(const float* context, int64_t samples);
  int64_t samples() const { return samples_; }

  // ε for the prepared batch: x_t samples × T × d, one β per sample, out
  // samples × T × d.
  void eps(const float* x_t, const float* beta, float* out);

  // Classifier-free guidance on a batch prepared as [unconditional B;
  // conditional B]: both halves see x_t (B × T × d) and β (B values).
  // eps_out (B × T × d) = e_u + guidance·(e_c − e_u); raw_out (2B × T × d, or
  // nullptr) receives the network output.
  void guided_eps(const float* x_t, const float* beta, float guidance, float* eps_out, float* raw_out = nullptr);

 private:
  struct Norm {
    kernels::AlignedFloats gamma, beta;
    float eps = 1e-5f;
  };
  struct Block {
    Norm norm1, norm2;
    kernels::PackedLinear qkv, proj, fc1, fc2;
  };
  // One evaluation: network sample s reads x_t sample s % x_t_samples.
  struct Pass {
    const float* x_t;
    int64_t x_t_samples;
    float* out;
  };

  void forward(const Pass& pass);
  void run_member(int thread, const Pass& pass);
  void layer_norm(const Norm& norm, const float* x, int64_t rows, float* y) const;

  const kernels::KernelSet& kernels_;
  int64_t frames_ = 0, latent_ = 0, context_ = 0, width_ = 0, heads_ = 0, head_dim_ = 0;
  int64_t mlp_width_ = 0, head_width_ = 0;
  float scale_ = 0.0f;

  kernels::AlignedFloats weights_;  // every packed layer, in one block
  kernels::PackedLinear in_latent_, in_context_, head_first_, head_second_;
  kernels::AlignedFloats in_time_;  // 3 × width: the columns of W for β, sin β, cos β
  kernels::AlignedFloats pos_;      // T × width
  std::vector<Block> blocks_;
  size_t encoder_depth_ = 0;
  Norm mid_norm_, final_norm_;

  kernels::ThreadTeam team_;
  // The team as groups × members: a group owns a contiguous range of samples,
  // its members split the columns (and heads) of every layer between them.
  int groups_ = 1, members_ = 1;
  std::vector<std::unique_ptr<kernels::SpinBarrier>> barriers_;  // one per group

  // Per prepared batch (rows = samples × T), all in one block.
  int64_t samples_ = 0;
  std::vector<float> beta_;
  kernels::AlignedFloats activations_;
  float* context_part_ = nullptr;  // rows × width
  float* x_ = nullptr;             // rows × width, the residual stream
  float* normed_ = nullptr;        // threads × rows × width, each thread's LayerNorm output
  float* qkv_ = nullptr;           // rows × 3·width
  float* attended_ = nullptr;      // rows × width
  float* mlp_ = nullptr;           // rows × mlp width
  float* head_mid_ = nullptr;      // rows × head width
  float* raw_ = nullptr;           // rows × d, guided output when the caller wants none
};

}  // namespace c2g2::sampler
