#include "model/audio_front_end_kernels.h"

#include <algorithm>
#include <vector>

// Plain loops over the 16 or 32 channels of a frame, which the compiler turns
// into whole-vector operations; -O3 for this file (CMakeLists.txt).
#define C2G2_FRONT_END_CLONES __attribute__((target_clones("avx512f", "default")))

namespace c2g2::model::kernels {
namespace {

// Partial sums are kept in float over this many frames, then added in double.
constexpr int64_t kSumBlock = 256;

// The clip with its zero padding on both sides and enough zeros after it for
// the last frame's taps.
std::vector<float> padded_clip(const float* wav, int64_t samples) {
  std::vector<float> x(static_cast<size_t>(samples + 2 * kPadding0 + kStride0), 0.0f);
  std::copy(wav, wav + samples, x.begin() + kPadding0);
  return x;
}

}  // namespace

C2G2_FRONT_END_CLONES
void first_conv_forward(const float* wav, int64_t samples, const float* w0, const float* b0, float* y0,
                        double* sum, double* square_sum) {
  const std::vector<float> x = padded_clip(wav, samples);
  const int64_t n0 = frames0(samples);
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    float block_sum[kChannels0] = {}, block_squares[kChannels0] = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t) {
      float acc[kChannels0];
      for (int64_t c = 0; c < kChannels0; ++c) acc[c] = b0[c];
      const float* in = x.data() + t * kStride0;
      for (int64_t j = 0; j < kTaps; ++j)
        for (int64_t c = 0; c < kChannels0; ++c) acc[c] += w0[j * kChannels0 + c] * in[j];
      for (int64_t c = 0; c < kChannels0; ++c) {
        y0[t * kChannels0 + c] = acc[c];
        block_sum[c] += acc[c];
        block_squares[c] += acc[c] * acc[c];
      }
    }
    for (int64_t c = 0; c < kChannels0; ++c) {
      sum[c] += block_sum[c];
      square_sum[c] += block_squares[c];
    }
  }
}

namespace {

// One output frame's 15 input frames after BatchNorm and LeakyReLU.
inline void activated_window(const float* y0_rows, const float* scale, const float* shift, float* a) {
  for (int64_t j = 0; j < kTaps; ++j)
    for (int64_t c = 0; c < kChannels0; ++c) {
      const float u = y0_rows[j * kChannels0 + c] * scale[c] + shift[c];
      a[j * kChannels0 + c] = u > 0.0f ? u : kLeakySlope * u;
    }
}

}  // namespace

C2G2_FRONT_END_CLONES
void second_conv_forward(const float* y0, int64_t samples, const float* scale, const float* shift, const float* w1,
                         const float* b1, float* y1) {
  const int64_t n1 = frames1(samples);
  float a[kWindow1];
  for (int64_t t = 0; t < n1; ++t) {
    activated_window(y0 + t * kStride1 * kChannels0, scale, shift, a);
    float acc[kChannels1];
    for (int64_t o = 0; o < kChannels1; ++o) acc[o] = b1[o];
    for (int64_t i = 0; i < kWindow1; ++i)
      for (int64_t o = 0; o < kChannels1; ++o) acc[o] += w1[i * kChannels1 + o] * a[i];
    for (int64_t o = 0; o < kChannels1; ++o) y1[o * n1 + t] = acc[o];
  }
}

C2G2_FRONT_END_CLONES
void second_conv_backward(const float* y0, int64_t samples, const float* scale, const float* shift,
                          const float* mean, const float* rstd, const float* w1, const float* gy1, float* gz,
                          float* gw1, float* gb1, double* gz_sum, double* gz_xhat_sum) {
  const int64_t n0 = frames0(samples), n1 = frames1(samples);
  std::fill(gz, gz + n0 * kChannels0, 0.0f);
  float a[kWindow1];
  for (int64_t t = 0; t < n1; ++t) {
    activated_window(y0 + t * kStride1 * kChannels0, scale, shift, a);
    float h[kWindow1] = {};
    for (int64_t o = 0; o < kChannels1; ++o) {
      const float g = gy1[o * n1 + t];
      gb1[o] += g;
      const float* w = w1 + o * kWindow1;
      float* gw = gw1 + o * kWindow1;
      for (int64_t i = 0; i < kWindow1; ++i) {
        gw[i] += g * a[i];
        h[i] += g * w[i];
      }
    }
    float* out = gz + t * kStride1 * kChannels0;  // windows overlap: frames receive from up to three outputs
    for (int64_t i = 0; i < kWindow1; ++i) out[i] += h[i];
  }
  // Through the LeakyReLU (its slope at the pre-activation), and the sums the
  // BatchNorm's backward pass needs.
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    float block_gz[kChannels0] = {}, block_gz_xhat[kChannels0] = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t)
      for (int64_t c = 0; c < kChannels0; ++c) {
        const float y = y0[t * kChannels0 + c];
        const float u = y * scale[c] + shift[c];
        float& g = gz[t * kChannels0 + c];
        g = u > 0.0f ? g : kLeakySlope * g;
        block_gz[c] += g;
        block_gz_xhat[c] += g * ((y - mean[c]) * rstd[c]);
      }
    for (int64_t c = 0; c < kChannels0; ++c) {
      gz_sum[c] += block_gz[c];
      gz_xhat_sum[c] += block_gz_xhat[c];
    }
  }
}

C2G2_FRONT_END_CLONES
void first_conv_backward(const float* wav, int64_t samples, const float* y0, const float* gz, const float* mean,
                         const float* rstd, const float* gamma, const float* gz_mean, const float* gz_xhat_mean,
                         float* gw0, float* gb0) {
  const std::vector<float> x = padded_clip(wav, samples);
  const int64_t n0 = frames0(samples);
  for (int64_t begin = 0; begin < n0; begin += kSumBlock) {
    float block_gw[kTaps * kChannels0] = {}, block_gb[kChannels0] = {};
    for (int64_t t = begin; t < std::min(n0, begin + kSumBlock); ++t) {
      float gy[kChannels0];
      for (int64_t c = 0; c < kChannels0; ++c) {
        const float xhat = (y0[t * kChannels0 + c] - mean[c]) * rstd[c];
        gy[c] = gamma[c] * rstd[c] * (gz[t * kChannels0 + c] - gz_mean[c] - xhat * gz_xhat_mean[c]);
        block_gb[c] += gy[c];
      }
      const float* in = x.data() + t * kStride0;
      for (int64_t j = 0; j < kTaps; ++j)
        for (int64_t c = 0; c < kChannels0; ++c) block_gw[j * kChannels0 + c] += gy[c] * in[j];
    }
    for (int64_t i = 0; i < kTaps * kChannels0; ++i) gw0[i] += block_gw[i];
    for (int64_t c = 0; c < kChannels0; ++c) gb0[c] += block_gb[c];
  }
}

}  // namespace c2g2::model::kernels
