#include "model/audio_front_end_kernels.h"

#include <algorithm>
#include <vector>

// Each function is compiled twice, for AVX-512 and for plain x86-64, and
// the loader picks the clone the CPU runs. Vec16 is one frame's 16 channels:
// one zmm register in the AVX-512 clone, four SSE registers in the other.
// Under ThreadSanitizer only the plain clone is built: gcc instruments the
// clone resolver, which the loader runs before the TSan runtime is up.
#if defined(__SANITIZE_THREAD__)
#define C2G2_FRONT_END_CLONES
#else
#define C2G2_FRONT_END_CLONES __attribute__((target_clones("avx512f", "default")))
#endif
#define C2G2_INLINE inline __attribute__((always_inline))

namespace c2g2::model::kernels {
namespace {

typedef float Vec16 __attribute__((vector_size(64)));
static_assert(kChannels0 == 16 && kChannels1 == 2 * kChannels0, "the loops hold a frame's channels in Vec16s");

C2G2_INLINE Vec16 load16(const float* p) {
  Vec16 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
C2G2_INLINE void store16(float* p, Vec16 v) { __builtin_memcpy(p, &v, sizeof v); }
constexpr float kSlope = static_cast<float>(kLeakySlope);  // as libtorch applies it to float32
C2G2_INLINE Vec16 leaky_relu(Vec16 u) { return u > Vec16{} ? u : u * kSlope; }

// Partial sums are kept in float over this many frames, then added in double.
constexpr int64_t kSumBlock = 256;
// The second convolution's forward pass computes this many output frames at a time.
constexpr int64_t kFrameBlock = 6;

// Per-thread scratch, kept from call to call: fresh buffers of this size
// cost page faults on every training step.
float* scratch(std::vector<float>& buffer, size_t floats) {
  buffer.assign(floats, 0.0f);
  return buffer.data();
}

// The clip with its zero padding on both sides and enough zeros after it for
// the last frame's taps.
const float* padded_clip(const float* wav, int64_t samples) {
  static thread_local std::vector<float> buffer;
  float* x = scratch(buffer, static_cast<size_t>(samples + 2 * kPadding0 + kStride0));
  std::copy(wav, wav + samples, x + kPadding0);
  return x;
}

// LeakyReLU(y0·scale + shift) for every frame, with zero frames after them
// for the last block of output frames.
const float* activated(const float* y0, int64_t n0, const float* scale, const float* shift) {
  static thread_local std::vector<float> buffer;
  float* a = scratch(buffer, static_cast<size_t>((n0 + kFrameBlock * kStride1) * kChannels0));
  const Vec16 s = load16(scale), b = load16(shift);
  for (int64_t t = 0; t < n0; ++t) store16(a + t * kChannels0, leaky_relu(load16(y0 + t * kChannels0) * s + b));
  return a;
}

C2G2_INLINE void add_to(double* total, Vec16 part) {
  for (int64_t c = 0; c < kChannels0; ++c) total[c] += part[c];
}

}  // namespace

C2G2_FRONT_END_CLONES
void first_conv_forward(const float* wav, int64_t samples, const float* w0, const float* b0, float* y0,
                        double* sum, double* square_sum) {
  const float* x = padded_clip(wav, samples);
  const int64_t n0 = frames0(samples);
  Vec16 w[kTaps];
  for (int64_t j = 0; j < kTaps; ++j) w[j] = load16(w0 + j * kChannels0);
  const Vec16 bias = load16(b0);
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    Vec16 block_sum = {}, block_squares = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t) {
      const float* in = x + t * kStride0;
      Vec16 acc = bias;
      for (int64_t j = 0; j < kTaps; ++j) acc += w[j] * in[j];
      store16(y0 + t * kChannels0, acc);
      block_sum += acc;
      block_squares += acc * acc;
    }
    add_to(sum, block_sum);
    add_to(square_sum, block_squares);
  }
}

C2G2_FRONT_END_CLONES
void second_conv_forward(const float* y0, int64_t samples, const float* scale, const float* shift, const float* w1,
                         const float* b1, float* y1) {
  const int64_t n0 = frames0(samples), n1 = frames1(samples);
  const float* a = activated(y0, n0, scale, shift);
  for (int64_t t0 = 0; t0 < n1; t0 += kFrameBlock) {
    Vec16 low[kFrameBlock], high[kFrameBlock];  // outputs 0-15 and 16-31 of each frame
    for (int64_t u = 0; u < kFrameBlock; ++u) {
      low[u] = load16(b1);
      high[u] = load16(b1 + kChannels0);
    }
    const float* in = a + t0 * kStride1 * kChannels0;
    for (int64_t i = 0; i < kWindow1; ++i) {
      const Vec16 w_low = load16(w1 + i * kChannels1), w_high = load16(w1 + i * kChannels1 + kChannels0);
#pragma GCC unroll 6
      for (int64_t u = 0; u < kFrameBlock; ++u) {
        const float v = in[u * kStride1 * kChannels0 + i];
        low[u] += w_low * v;
        high[u] += w_high * v;
      }
    }
    for (int64_t u = 0; u < std::min(kFrameBlock, n1 - t0); ++u)
      for (int64_t c = 0; c < kChannels0; ++c) {
        y1[c * n1 + t0 + u] = low[u][c];
        y1[(c + kChannels0) * n1 + t0 + u] = high[u][c];
      }
  }
}

C2G2_FRONT_END_CLONES
void second_conv_backward(const float* y0, int64_t samples, const float* scale, const float* shift,
                          const float* mean, const float* rstd, const float* w1, const float* gy1, float* gz,
                          float* gw1, float* gb1, double* gz_sum, double* gz_xhat_sum) {
  const int64_t n0 = frames0(samples), n1 = frames1(samples);
  const float* a = activated(y0, n0, scale, shift);
  // Into the activation: each output frame's gradient spread back over its 15
  // input frames (windows overlap, so frames receive from up to three).
  std::fill(gz, gz + n0 * kChannels0, 0.0f);
  for (int64_t t = 0; t < n1; ++t) {
    Vec16 h[kTaps] = {};  // one accumulator per tap: independent chains
    for (int64_t o = 0; o < kChannels1; ++o) {
      const float g = gy1[o * n1 + t];
#pragma GCC unroll 15
      for (int64_t j = 0; j < kTaps; ++j) h[j] += load16(w1 + o * kWindow1 + j * kChannels0) * g;
    }
    float* rows = gz + t * kStride1 * kChannels0;
    for (int64_t j = 0; j < kTaps; ++j) store16(rows + j * kChannels0, load16(rows + j * kChannels0) + h[j]);
  }
  // The weights: per tap, 16 output channels' gradients held in registers
  // over all output frames.
  for (int64_t j = 0; j < kTaps; ++j)
    for (int64_t o0 = 0; o0 < kChannels1; o0 += kChannels0) {
      Vec16 acc[kChannels0] = {};
      for (int64_t t = 0; t < n1; ++t) {
        const Vec16 v = load16(a + (t * kStride1 + j) * kChannels0);
#pragma GCC unroll 16
        for (int64_t o = 0; o < kChannels0; ++o) acc[o] += v * gy1[(o0 + o) * n1 + t];
      }
      for (int64_t o = 0; o < kChannels0; ++o) {
        float* gw = gw1 + (o0 + o) * kWindow1 + j * kChannels0;
        store16(gw, load16(gw) + acc[o]);
      }
    }
  for (int64_t o = 0; o < kChannels1; ++o) {
    float total = 0.0f;
    for (int64_t t = 0; t < n1; ++t) total += gy1[o * n1 + t];
    gb1[o] += total;
  }
  // Through the LeakyReLU (its slope at the pre-activation), and the sums the
  // BatchNorm's backward pass needs.
  const Vec16 s = load16(scale), b = load16(shift), m = load16(mean), r = load16(rstd);
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    Vec16 block_gz = {}, block_gz_xhat = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t) {
      const Vec16 y = load16(y0 + t * kChannels0);
      Vec16 g = load16(gz + t * kChannels0);
      g = y * s + b > Vec16{} ? g : g * kSlope;
      store16(gz + t * kChannels0, g);
      block_gz += g;
      block_gz_xhat += g * ((y - m) * r);
    }
    add_to(gz_sum, block_gz);
    add_to(gz_xhat_sum, block_gz_xhat);
  }
}

C2G2_FRONT_END_CLONES
void first_conv_backward(const float* wav, int64_t samples, const float* y0, const float* gz, const float* mean,
                         const float* rstd, const float* gamma, const float* gz_mean, const float* gz_xhat_mean,
                         float* gw0, float* gb0) {
  const float* x = padded_clip(wav, samples);
  const int64_t n0 = frames0(samples);
  const Vec16 m = load16(mean), r = load16(rstd), gr = load16(gamma) * r;
  const Vec16 g_mean = load16(gz_mean), g_xhat_mean = load16(gz_xhat_mean);
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    Vec16 block_gw[kTaps] = {}, block_gb = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t) {
      const Vec16 xhat = (load16(y0 + t * kChannels0) - m) * r;
      const Vec16 gy = gr * (load16(gz + t * kChannels0) - g_mean - xhat * g_xhat_mean);
      block_gb += gy;
      const float* in = x + t * kStride0;
      for (int64_t j = 0; j < kTaps; ++j) block_gw[j] += gy * in[j];
    }
    for (int64_t j = 0; j < kTaps; ++j) store16(gw0 + j * kChannels0, load16(gw0 + j * kChannels0) + block_gw[j]);
    store16(gb0, load16(gb0) + block_gb);
  }
}

}  // namespace c2g2::model::kernels
