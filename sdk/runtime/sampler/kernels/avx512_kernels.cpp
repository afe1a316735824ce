// AVX-512 kernels (compiled with -mavx512f; reached only after the CPU check
// in kernel_set.cpp). The GEMM keeps a 12-row × 32-column tile of y in 24
// zmm accumulators and streams one packed weight panel per tile column: on
// one Zen 5 core it runs the predictor's shapes (34–68 rows) at 170–210
// GFLOP/s, where OpenBLAS 0.3.21 (its AVX2 kernels on that CPU) gives 70–93.
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sampler/kernels/avx512_math.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2::sampler::kernels {
namespace {

constexpr int kTileRows = 12;
static_assert(kPanel == 32, "the GEMM tile is two zmm registers wide");

// GELU rows are finished four at a time (8 registers), see avx512_math.h.
constexpr int kGeluRows = 4;

template <int Rows>
inline void finish_gelu(const __m512* lo, const __m512* hi, __m512 bias0, __m512 bias1, float* c, int64_t ldc) {
  __m512 y[2 * Rows];
  for (int r = 0; r < Rows; ++r) {
    y[2 * r] = _mm512_add_ps(lo[r], bias0);
    y[2 * r + 1] = _mm512_add_ps(hi[r], bias1);
  }
  avx512::gelu(y);
  for (int r = 0; r < Rows; ++r) {
    _mm512_storeu_ps(c + r * ldc, y[2 * r]);
    _mm512_storeu_ps(c + r * ldc + 16, y[2 * r + 1]);
  }
}

// `next` (or nullptr) is a panel to pull towards the core meanwhile: the
// weights stream from L3 or memory, and the first row tile of a panel would
// otherwise wait for every line of it.
template <int MR, Epilogue E>
void gemm_tile(const float* a, int64_t lda, int64_t k_count, const float* panel, const float* bias, float* c,
               int64_t ldc, const float* next) {
  __m512 lo[MR], hi[MR];
#pragma GCC unroll 12
  for (int r = 0; r < MR; ++r) lo[r] = hi[r] = _mm512_setzero_ps();
  for (int64_t k = 0; k < k_count; ++k) {
    if (next) {
      _mm_prefetch(reinterpret_cast<const char*>(next + k * kPanel), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(next + k * kPanel + 16), _MM_HINT_T0);
    }
    const __m512 b0 = _mm512_load_ps(panel + k * kPanel);
    const __m512 b1 = _mm512_load_ps(panel + k * kPanel + 16);
#pragma GCC unroll 12
    for (int r = 0; r < MR; ++r) {
      const __m512 x = _mm512_set1_ps(a[r * lda + k]);
      lo[r] = _mm512_fmadd_ps(x, b0, lo[r]);
      hi[r] = _mm512_fmadd_ps(x, b1, hi[r]);
    }
  }
  const __m512 bias0 = _mm512_load_ps(bias), bias1 = _mm512_load_ps(bias + 16);
  if constexpr (E == Epilogue::kGelu) {
    for (int r = 0; r + kGeluRows <= MR; r += kGeluRows)
      finish_gelu<kGeluRows>(lo + r, hi + r, bias0, bias1, c + r * ldc, ldc);
    constexpr int kDone = MR / kGeluRows * kGeluRows;
    if constexpr (kDone < MR) finish_gelu<MR - kDone>(lo + kDone, hi + kDone, bias0, bias1, c + kDone * ldc, ldc);
  } else {
#pragma GCC unroll 12
    for (int r = 0; r < MR; ++r) {
      __m512 y0 = _mm512_add_ps(lo[r], bias0), y1 = _mm512_add_ps(hi[r], bias1);
      if constexpr (E == Epilogue::kAccumulate) {
        y0 = _mm512_add_ps(_mm512_loadu_ps(c + r * ldc), y0);
        y1 = _mm512_add_ps(_mm512_loadu_ps(c + r * ldc + 16), y1);
      }
      _mm512_storeu_ps(c + r * ldc, y0);
      _mm512_storeu_ps(c + r * ldc + 16, y1);
    }
  }
}

using TileFn = void (*)(const float*, int64_t, int64_t, const float*, const float*, float*, int64_t, const float*);

// tiles<E>()[m] computes an m-row tile, 1 ≤ m ≤ kTileRows.
template <Epilogue E, int... M>
constexpr auto make_tiles(std::integer_sequence<int, M...>) {
  return std::array<TileFn, sizeof...(M) + 1>{nullptr, gemm_tile<M + 1, E>...};
}
template <Epilogue E>
const std::array<TileFn, kTileRows + 1>& tiles() {
  static constexpr auto table = make_tiles<E>(std::make_integer_sequence<int, kTileRows>{});
  return table;
}

void gemm(const float* a, int64_t lda, int64_t rows, const PackedLinear& w, int64_t panel_begin, int64_t panel_end,
          float* c, int64_t ldc, Epilogue epilogue) {
  const auto& table = epilogue == Epilogue::kStore        ? tiles<Epilogue::kStore>()
                      : epilogue == Epilogue::kAccumulate ? tiles<Epilogue::kAccumulate>()
                                                          : tiles<Epilogue::kGelu>();
  // Panel-outer: one panel (≤ 128 KiB) stays in L1/L2 across the row tiles.
  for (int64_t p = panel_begin; p < panel_end; ++p) {
    const float* panel = w.panel(p);
    const float* bias = w.bias + p * kPanel;
    const float* next = p + 1 < panel_end ? w.panel(p + 1) : nullptr;
    for (int64_t r = 0; r < rows; r += kTileRows) {
      const int64_t m = std::min<int64_t>(kTileRows, rows - r);
      table[m](a + r * lda, lda, w.in, panel, bias, c + r * ldc + p * kPanel, ldc, r == 0 ? next : nullptr);
    }
  }
}

void layer_norm(const float* x, int64_t rows, int64_t width, const float* gamma, const float* beta, float eps,
                float* y) {
  const float inv_width = 1.0f / static_cast<float>(width);
  for (int64_t r = 0; r < rows; ++r) {
    const float* in = x + r * width;
    float* out = y + r * width;
    __m512 sum = _mm512_setzero_ps();
    for (int64_t i = 0; i < width; i += 16) sum = _mm512_add_ps(sum, _mm512_loadu_ps(in + i));
    const __m512 mean = _mm512_set1_ps(_mm512_reduce_add_ps(sum) * inv_width);
    __m512 square = _mm512_setzero_ps();
    for (int64_t i = 0; i < width; i += 16) {
      const __m512 d = _mm512_sub_ps(_mm512_loadu_ps(in + i), mean);
      square = _mm512_fmadd_ps(d, d, square);
    }
    const __m512 rstd = _mm512_set1_ps(1.0f / std::sqrt(_mm512_reduce_add_ps(square) * inv_width + eps));
    for (int64_t i = 0; i < width; i += 16) {
      const __m512 d = _mm512_mul_ps(_mm512_sub_ps(_mm512_loadu_ps(in + i), mean), rstd);
      _mm512_storeu_ps(out + i, _mm512_fmadd_ps(d, _mm512_loadu_ps(gamma + i), _mm512_loadu_ps(beta + i)));
    }
  }
}

// Softmax of `Rows` score rows of NB registers each (row r in s[r·NB ...]);
// lanes outside `last` of a row's final register are padding keys. Writes the
// normalised rows to p (stride kMaxFrames).
template <int Rows, int NB>
inline void softmax_rows(__m512 (&s)[Rows * NB], float scale, __mmask16 last, float (*p)[kMaxFrames]) {
  const __m512 vscale = _mm512_set1_ps(scale);
  for (int r = 0; r < Rows; ++r) {
    __m512* row = s + r * NB;
    for (int b = 0; b < NB; ++b) row[b] = _mm512_mul_ps(row[b], vscale);
    row[NB - 1] = _mm512_mask_mov_ps(_mm512_set1_ps(-INFINITY), last, row[NB - 1]);
    __m512 m = row[0];
    for (int b = 1; b < NB; ++b) m = _mm512_max_ps(m, row[b]);
    const __m512 max = _mm512_set1_ps(_mm512_reduce_max_ps(m));
    for (int b = 0; b < NB; ++b) row[b] = _mm512_sub_ps(row[b], max);
  }
  avx512::exp(s);
  for (int r = 0; r < Rows; ++r) {
    __m512* row = s + r * NB;
    row[NB - 1] = _mm512_maskz_mov_ps(last, row[NB - 1]);
    __m512 total = row[0];
    for (int b = 1; b < NB; ++b) total = _mm512_add_ps(total, row[b]);
    const __m512 inv = _mm512_set1_ps(1.0f / _mm512_reduce_add_ps(total));
    for (int b = 0; b < NB; ++b) _mm512_store_ps(p[r] + 16 * b, _mm512_mul_ps(row[b], inv));
  }
}

// One head with NB·16 ≥ frames key slots and HD·16 = head_dim. Queries go in
// tiles of four rows (padded with zero rows) so that both products keep
// several independent FMA chains in flight; kᵀ is staged for the scores.
template <int NB, int HD>
void attention_head(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, float scale,
                    float* out, int64_t ld_out) {
  constexpr int kKeys = NB * 16, kDim = HD * 16, kRows = 4;
  const int64_t padded_rows = (frames + kRows - 1) / kRows * kRows;
  static constexpr float kZeroRow[kDim] = {};
  alignas(64) float kt[kDim][kKeys];
  alignas(64) float p[kMaxFrames][kMaxFrames];
  for (int d = 0; d < kDim; ++d)
    for (int64_t j = 0; j < kKeys; ++j) kt[d][j] = j < frames ? k[j * ld_qkv + d] : 0.0f;
  const int64_t tail = frames - (NB - 1) * 16;
  const __mmask16 last = static_cast<__mmask16>((1u << tail) - 1u);

  for (int64_t i = 0; i < padded_rows; i += kRows) {
    const float* query[kRows];
    for (int r = 0; r < kRows; ++r) query[r] = i + r < frames ? q + (i + r) * ld_qkv : kZeroRow;
    __m512 s[kRows * NB];
    for (int j = 0; j < kRows * NB; ++j) s[j] = _mm512_setzero_ps();
    for (int d = 0; d < kDim; ++d) {
      __m512 key[NB];
      for (int b = 0; b < NB; ++b) key[b] = _mm512_load_ps(&kt[d][16 * b]);
      for (int r = 0; r < kRows; ++r) {
        const __m512 x = _mm512_set1_ps(query[r][d]);
        for (int b = 0; b < NB; ++b) s[r * NB + b] = _mm512_fmadd_ps(x, key[b], s[r * NB + b]);
      }
    }
    softmax_rows<kRows, NB>(s, scale, last, p + i);
  }

  for (int64_t i = 0; i < padded_rows; i += kRows) {
    __m512 o[kRows][HD];
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < HD; ++c) o[r][c] = _mm512_setzero_ps();
    for (int64_t j = 0; j < frames; ++j) {
      __m512 value[HD];
      for (int c = 0; c < HD; ++c) value[c] = _mm512_loadu_ps(v + j * ld_qkv + 16 * c);
      for (int r = 0; r < kRows; ++r) {
        const __m512 x = _mm512_set1_ps(p[i + r][j]);
        for (int c = 0; c < HD; ++c) o[r][c] = _mm512_fmadd_ps(x, value[c], o[r][c]);
      }
    }
    for (int r = 0; r < kRows && i + r < frames; ++r)
      for (int c = 0; c < HD; ++c) _mm512_storeu_ps(out + (i + r) * ld_out + 16 * c, o[r][c]);
  }
}

using HeadFn = void (*)(const float*, const float*, const float*, int64_t, int64_t, float, float*, int64_t);
constexpr int kMaxKeyBlocks = kMaxFrames / 16, kMaxDimBlocks = kMaxHeadDim / 16;

template <int NB, int... HD>
constexpr std::array<HeadFn, kMaxDimBlocks> head_row(std::integer_sequence<int, HD...>) {
  return {attention_head<NB, HD + 1>...};
}
template <int... NB>
constexpr std::array<std::array<HeadFn, kMaxDimBlocks>, kMaxKeyBlocks> head_table(std::integer_sequence<int, NB...>) {
  return {head_row<NB + 1>(std::make_integer_sequence<int, kMaxDimBlocks>{})...};
}

void attention(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, int64_t head_dim,
               float scale, float* out, int64_t ld_out) {
  static constexpr auto table = head_table(std::make_integer_sequence<int, kMaxKeyBlocks>{});
  table[(frames + 15) / 16 - 1][head_dim / 16 - 1](q, k, v, ld_qkv, frames, scale, out, ld_out);
}

}  // namespace

const KernelSet& avx512_kernel_table() {
  static const KernelSet set{"avx512", gemm, layer_norm, attention};
  return set;
}

}  // namespace c2g2::sampler::kernels
