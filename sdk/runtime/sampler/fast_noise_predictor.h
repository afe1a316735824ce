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
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "sampler/kernels/aligned_buffer.h"
#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/onednn_gemm.h"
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
  // What the GEMMs compute in; bf16 where oneDNN runs it under `isa`, float32
  // otherwise (precision() says which).
  kernels::Precision precision = kernels::Precision::kFp32;
  // float32 GEMMs through oneDNN too, where it runs under `isa`. Off by
  // default: on the predictor's 34-row GEMMs the whole guided step measured
  // slower than with the hand kernels (docs/performance.md), and the hand
  // kernels' ε does not depend on the thread count.
  bool onednn = false;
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
  kernels::Precision precision() const { return precision_; }
  // Whether oneDNN runs the GEMMs (the rest are the kernel set's).
  bool uses_onednn() const { return onednn_; }

  // Conditions the following calls on `context` (samples × T × C floats):
  // precomputes context·W_cᵀ + bias + positional table and sizes the buffers.
  void prepare(const float* context, int64_t samples);
  int64_t samples() const { return samples_; }

  // Floating-point operations of one evaluation of `samples` samples: the
  // GEMMs and attention (the context part, computed once by prepare(), not
  // counted).
  double flops(int64_t samples) const;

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

  // A thread's oneDNN call sites in the order it reaches them in a pass.
  struct Sites {
    std::vector<kernels::OnednnGemm> gemms;
    size_t next = 0;
  };

  void forward(const Pass& pass);
  void run_member(int thread, const Pass& pass);
  // kernels_.gemm's contract, through oneDNN where it runs this GEMM.
  void gemm(int thread, const float* a, int64_t lda, int64_t rows, const kernels::PackedLinear& w,
            int64_t panel_begin, int64_t panel_end, float* c, int64_t ldc, kernels::Epilogue epilogue);
  const kernels::OnednnWeights& onednn_weights(const kernels::PackedLinear& w, int64_t panel_begin,
                                               int64_t panel_end, int64_t rows);
  void layer_norm(const Norm& norm, const float* x, int64_t rows, float* y) const;

  const kernels::KernelSet& kernels_;
  kernels::Precision precision_ = kernels::Precision::kFp32;
  bool onednn_ = false;
  // oneDNN's AVX2 matmul applies GELU after the GEMM: the hand kernel is 1.6×
  // faster on fc1 there (bench_gemm), so it keeps that layer.
  bool hand_gelu_ = false;
  std::mutex onednn_mutex_;  // guards onednn_weights_ (filled by the first pass's threads)
  std::map<std::tuple<const kernels::PackedLinear*, int64_t, int64_t>, std::unique_ptr<kernels::OnednnWeights>>
      onednn_weights_;
  std::vector<Sites> sites_;  // one per thread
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

  // A group's activations, its rows only, in a block of its own: a core's
  // prefetchers running past the end of one buffer would otherwise pull in
  // lines that another core is writing.
  struct GroupActivations {
    kernels::AlignedFloats block;
    float* x = nullptr;         // rows × width, the residual stream
    float* normed = nullptr;    // members × rows × width, each member's LayerNorm output
    float* qkv = nullptr;       // rows × 3·width
    float* attended = nullptr;  // rows × width
    float* mlp = nullptr;       // rows × mlp width
    float* head_mid = nullptr;  // rows × head width
  };

  // Per prepared batch (rows = samples × T).
  int64_t samples_ = 0;
  std::vector<float> beta_;
  kernels::AlignedFloats shared_;  // context_part_ and raw_
  float* context_part_ = nullptr;  // rows × width, read by every group
  float* raw_ = nullptr;           // rows × d, guided output when the caller wants none
  std::vector<GroupActivations> group_activations_;  // one per group
};

}  // namespace c2g2::sampler
