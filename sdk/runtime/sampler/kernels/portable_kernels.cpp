// Plain C++ kernels for CPUs without AVX2: the same layouts and the same
// float32 arithmetic as the vector sets, written as loops the compiler can
// vectorise for the baseline instruction set.
#include <algorithm>
#include <cmath>

#include "sampler/kernels/kernel_set.h"

namespace c2g2::sampler::kernels {
namespace {

constexpr int64_t kRowTile = 4;
constexpr float kSqrtHalf = 0.70710678118654752f;

float apply(Epilogue epilogue, float previous, float y) {
  switch (epilogue) {
    case Epilogue::kStore:
      return y;
    case Epilogue::kAccumulate:
      return previous + y;
    case Epilogue::kGelu:
      return 0.5f * y * (1.0f + std::erf(y * kSqrtHalf));
  }
  return y;
}

void gemm(const float* a, int64_t lda, int64_t rows, const PackedLinear& w, int64_t panel_begin, int64_t panel_end,
          float* c, int64_t ldc, Epilogue epilogue) {
  const int64_t k_count = w.in;
  for (int64_t p = panel_begin; p < panel_end; ++p) {
    const float* panel = w.panel(p);
    const float* bias = w.bias + p * kPanel;
    for (int64_t r0 = 0; r0 < rows; r0 += kRowTile) {
      const int64_t tile = std::min(kRowTile, rows - r0);
      float acc[kRowTile][kPanel] = {};
      for (int64_t k = 0; k < k_count; ++k) {
        const float* b = panel + k * kPanel;
        for (int64_t r = 0; r < tile; ++r) {
          const float x = a[(r0 + r) * lda + k];
          for (int64_t j = 0; j < kPanel; ++j) acc[r][j] += x * b[j];
        }
      }
      for (int64_t r = 0; r < tile; ++r) {
        float* out = c + (r0 + r) * ldc + p * kPanel;
        for (int64_t j = 0; j < kPanel; ++j) out[j] = apply(epilogue, out[j], acc[r][j] + bias[j]);
      }
    }
  }
}

void layer_norm(const float* x, int64_t rows, int64_t width, const float* gamma, const float* beta, float eps,
                float* y) {
  for (int64_t r = 0; r < rows; ++r) {
    const float* in = x + r * width;
    float* out = y + r * width;
    float sum = 0.0f;
    for (int64_t i = 0; i < width; ++i) sum += in[i];
    const float mean = sum / static_cast<float>(width);
    float square = 0.0f;
    for (int64_t i = 0; i < width; ++i) square += (in[i] - mean) * (in[i] - mean);
    const float rstd = 1.0f / std::sqrt(square / static_cast<float>(width) + eps);
    for (int64_t i = 0; i < width; ++i) out[i] = (in[i] - mean) * rstd * gamma[i] + beta[i];
  }
}

void attention(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, int64_t head_dim,
               float scale, float* out, int64_t ld_out) {
  float p[kMaxFrames];
  for (int64_t i = 0; i < frames; ++i) {
    const float* qi = q + i * ld_qkv;
    float max = -INFINITY;
    for (int64_t j = 0; j < frames; ++j) {
      const float* kj = k + j * ld_qkv;
      float dot = 0.0f;
      for (int64_t d = 0; d < head_dim; ++d) dot += qi[d] * kj[d];
      p[j] = dot * scale;
      max = std::max(max, p[j]);
    }
    float sum = 0.0f;
    for (int64_t j = 0; j < frames; ++j) sum += p[j] = std::exp(p[j] - max);
    const float inv = 1.0f / sum;
    float* oi = out + i * ld_out;
    std::fill(oi, oi + head_dim, 0.0f);
    for (int64_t j = 0; j < frames; ++j) {
      const float pj = p[j] * inv;
      const float* vj = v + j * ld_qkv;
      for (int64_t d = 0; d < head_dim; ++d) oi[d] += pj * vj[d];
    }
  }
}

}  // namespace

const KernelSet& portable_kernels() {
  static const KernelSet set{"portable", Isa::kPortable, gemm, layer_norm, attention};
  return set;
}

}  // namespace c2g2::sampler::kernels
