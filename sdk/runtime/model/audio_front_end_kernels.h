// The loops behind the audio encoder's first block and second convolution
// (audio_front_end.h), one clip at a time: the first convolution's output is
// kept channels-last so that each frame's 16 channels are one vector, and the
// BatchNorm and LeakyReLU between the two convolutions are applied on the fly
// instead of in passes of their own over the largest tensor of the encoder.
// The encoder builds its layers from these constants. No torch here; each function is compiled for AVX-512 and for plain x86-64,
// and the loader picks the one the CPU runs.
#pragma once

#include <cstdint>

namespace c2g2::model::kernels {

inline constexpr int64_t kTaps = 15;       // both convolutions' kernel width
inline constexpr int64_t kStride0 = 5;     // first convolution: 1 → 16 channels
inline constexpr int64_t kPadding0 = 1600;
inline constexpr int64_t kChannels0 = 16;
inline constexpr int64_t kStride1 = 6;     // second convolution: 16 → 32 channels
inline constexpr int64_t kChannels1 = 32;
inline constexpr int64_t kWindow1 = kTaps * kChannels0;  // one output frame's inputs, contiguous channels-last
inline constexpr double kLeakySlope = 0.3;  // of every LeakyReLU in the encoder

inline int64_t frames0(int64_t samples) { return (samples + 2 * kPadding0 - kTaps) / kStride0 + 1; }
inline int64_t frames1(int64_t samples) { return (frames0(samples) - kTaps) / kStride1 + 1; }

// y0[t][c] = b0[c] + Σ_j w0[j][c]·wav[5t + j − 1600] (zero outside the clip);
// each channel's sum and sum of squares are added to sum[c] and square_sum[c].
void first_conv_forward(const float* wav, int64_t samples, const float* w0 /*[15][16]*/, const float* b0, float* y0,
                        double* sum, double* square_sum);

// y1[o][t] = b1[o] + Σ_{j,c} w1[j][c][o]·a[6t + j][c], a = LeakyReLU(y0·scale + shift).
void second_conv_forward(const float* y0, int64_t samples, const float* scale, const float* shift,
                         const float* w1 /*[15·16][32]*/, const float* b1, float* y1 /*[32][frames1]*/);

// Back through the second convolution and the activation: gz[t][c], the
// gradient at the BatchNorm's output, is written for every frame; gw1[o][j][c]
// and gb1 are accumulated, and per channel Σ gz and Σ gz·x̂ with
// x̂ = (y0 − mean)·rstd.
void second_conv_backward(const float* y0, int64_t samples, const float* scale, const float* shift,
                          const float* mean, const float* rstd, const float* w1 /*[32][15·16]*/,
                          const float* gy1 /*[32][frames1]*/, float* gz, float* gw1, float* gb1, double* gz_sum,
                          double* gz_xhat_sum);

// Back through the BatchNorm and the first convolution: gy0 = gamma·rstd·(gz −
// gz_mean − x̂·gz_xhat_mean) (both means zero for running statistics), and
// gw0[j][c], gb0 accumulated from it.
void first_conv_backward(const float* wav, int64_t samples, const float* y0, const float* gz, const float* mean,
                         const float* rstd, const float* gamma, const float* gz_mean, const float* gz_xhat_mean,
                         float* gw0, float* gb0);

}  // namespace c2g2::model::kernels
