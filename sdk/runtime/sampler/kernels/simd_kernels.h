// The GEMM, LayerNorm and attention kernels written once over an instruction
// set's primitives S (avx2_math.h, avx512_math.h): S gives the register width
// and the tile sizes that fit its register file. Include only from the
// translation unit compiled for S's instruction set (every function here is a
// template over S, so no instantiation is shared between instruction sets).
//
// The GEMM keeps an S::kTileRows × 32-column tile of y in accumulators and
// streams one packed weight panel per tile column.
#pragma once

#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/simd_math.h"

namespace c2g2::sampler::kernels::simd {

// Registers one 32-column panel row takes.
template <class S>
inline constexpr int kPanelRegs = static_cast<int>(kPanel) / S::kLanes;

template <class S, int Rows>
inline void finish_gelu(const typename S::V (*acc)[kPanelRegs<S>], const typename S::V* bias, float* c, int64_t ldc) {
  constexpr int R = kPanelRegs<S>;
  typename S::V y[Rows * R];
  for (int r = 0; r < Rows; ++r)
    for (int j = 0; j < R; ++j) y[r * R + j] = S::add(acc[r][j], bias[j]);
  gelu<S>(y);
  for (int r = 0; r < Rows; ++r)
    for (int j = 0; j < R; ++j) S::storeu(c + r * ldc + j * S::kLanes, y[r * R + j]);
}

// `next` (or nullptr) is a panel to pull towards the core meanwhile: the
// weights stream from L3 or memory, and the first row tile of a panel would
// otherwise wait for every line of it.
template <class S, int MR, Epilogue E>
void gemm_tile(const float* a, int64_t lda, int64_t k_count, const float* panel, const float* bias, float* c,
               int64_t ldc, const float* next) {
  using V = typename S::V;
  constexpr int R = kPanelRegs<S>;
  V acc[MR][R];
#pragma GCC unroll 16
  for (int r = 0; r < MR; ++r)
#pragma GCC unroll 4
    for (int j = 0; j < R; ++j) acc[r][j] = S::zero();
  for (int64_t k = 0; k < k_count; ++k) {
    if (next) {  // one panel row is 128 bytes, two cache lines
      _mm_prefetch(reinterpret_cast<const char*>(next + k * kPanel), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(next + k * kPanel + 16), _MM_HINT_T0);
    }
    V b[R];
#pragma GCC unroll 4
    for (int j = 0; j < R; ++j) b[j] = S::load(panel + k * kPanel + j * S::kLanes);
#pragma GCC unroll 16
    for (int r = 0; r < MR; ++r) {
      const V x = S::set1(a[r * lda + k]);
#pragma GCC unroll 4
      for (int j = 0; j < R; ++j) acc[r][j] = S::fmadd(x, b[j], acc[r][j]);
    }
  }
  V bias_regs[R];
  for (int j = 0; j < R; ++j) bias_regs[j] = S::load(bias + j * S::kLanes);
  if constexpr (E == Epilogue::kGelu) {
    constexpr int kStep = S::kGeluRows;
    for (int r = 0; r + kStep <= MR; r += kStep) finish_gelu<S, kStep>(acc + r, bias_regs, c + r * ldc, ldc);
    constexpr int kDone = MR / kStep * kStep;
    if constexpr (kDone < MR) finish_gelu<S, MR - kDone>(acc + kDone, bias_regs, c + kDone * ldc, ldc);
  } else {
#pragma GCC unroll 16
    for (int r = 0; r < MR; ++r)
#pragma GCC unroll 4
      for (int j = 0; j < R; ++j) {
        V y = S::add(acc[r][j], bias_regs[j]);
        if constexpr (E == Epilogue::kAccumulate) y = S::add(S::loadu(c + r * ldc + j * S::kLanes), y);
        S::storeu(c + r * ldc + j * S::kLanes, y);
      }
  }
}

using TileFn = void (*)(const float*, int64_t, int64_t, const float*, const float*, float*, int64_t, const float*);

// tiles<S, E>()[m] computes an m-row tile, 1 ≤ m ≤ S::kTileRows.
template <class S, Epilogue E, int... M>
constexpr auto make_tiles(std::integer_sequence<int, M...>) {
  return std::array<TileFn, sizeof...(M) + 1>{nullptr, gemm_tile<S, M + 1, E>...};
}
template <class S, Epilogue E>
const std::array<TileFn, S::kTileRows + 1>& tiles() {
  static constexpr auto table = make_tiles<S, E>(std::make_integer_sequence<int, S::kTileRows>{});
  return table;
}

template <class S>
void gemm(const float* a, int64_t lda, int64_t rows, const PackedLinear& w, int64_t panel_begin, int64_t panel_end,
          float* c, int64_t ldc, Epilogue epilogue) {
  const auto& table = epilogue == Epilogue::kStore        ? tiles<S, Epilogue::kStore>()
                      : epilogue == Epilogue::kAccumulate ? tiles<S, Epilogue::kAccumulate>()
                                                          : tiles<S, Epilogue::kGelu>();
  // Panel-outer: one panel (≤ 128 KiB) stays in L1/L2 across the row tiles.
  for (int64_t p = panel_begin; p < panel_end; ++p) {
    const float* panel = w.panel(p);
    const float* bias = w.bias + p * kPanel;
    const float* next = p + 1 < panel_end ? w.panel(p + 1) : nullptr;
    for (int64_t r = 0; r < rows; r += S::kTileRows) {
      const int64_t m = std::min<int64_t>(S::kTileRows, rows - r);
      table[m](a + r * lda, lda, w.in, panel, bias, c + r * ldc + p * kPanel, ldc, r == 0 ? next : nullptr);
    }
  }
}

template <class S>
void layer_norm(const float* x, int64_t rows, int64_t width, const float* gamma, const float* beta, float eps,
                float* y) {
  using V = typename S::V;
  const float inv_width = 1.0f / static_cast<float>(width);
  for (int64_t r = 0; r < rows; ++r) {
    const float* in = x + r * width;
    float* out = y + r * width;
    V sum = S::zero();
    for (int64_t i = 0; i < width; i += S::kLanes) sum = S::add(sum, S::loadu(in + i));
    const V mean = S::set1(S::sum(sum) * inv_width);
    V square = S::zero();
    for (int64_t i = 0; i < width; i += S::kLanes) {
      const V d = S::sub(S::loadu(in + i), mean);
      square = S::fmadd(d, d, square);
    }
    const V rstd = S::set1(1.0f / std::sqrt(S::sum(square) * inv_width + eps));
    for (int64_t i = 0; i < width; i += S::kLanes) {
      const V d = S::mul(S::sub(S::loadu(in + i), mean), rstd);
      S::storeu(out + i, S::fmadd(d, S::loadu(gamma + i), S::loadu(beta + i)));
    }
  }
}

// Softmax of `Rows` score rows of NB registers each (row r in s[r·NB ...]);
// lanes outside `last` of a row's final register are padding keys. Writes the
// normalised rows to p (stride kMaxFrames).
template <class S, int Rows, int NB>
inline void softmax_rows(typename S::V (&s)[Rows * NB], float scale, typename S::Mask last, float (*p)[kMaxFrames]) {
  using V = typename S::V;
  const V vscale = S::set1(scale);
  for (int r = 0; r < Rows; ++r) {
    V* row = s + r * NB;
    for (int b = 0; b < NB; ++b) row[b] = S::mul(row[b], vscale);
    row[NB - 1] = S::keep(last, row[NB - 1], S::set1(-INFINITY));
    V m = row[0];
    for (int b = 1; b < NB; ++b) m = S::max(m, row[b]);
    const V max = S::set1(S::max_lane(m));
    for (int b = 0; b < NB; ++b) row[b] = S::sub(row[b], max);
  }
  exp<S>(s);
  for (int r = 0; r < Rows; ++r) {
    V* row = s + r * NB;
    row[NB - 1] = S::keep(last, row[NB - 1], S::zero());
    V total = row[0];
    for (int b = 1; b < NB; ++b) total = S::add(total, row[b]);
    const V inv = S::set1(1.0f / S::sum(total));
    for (int b = 0; b < NB; ++b) S::store(p[r] + S::kLanes * b, S::mul(row[b], inv));
  }
}

// Query rows a tile of the attention products takes: as many as keep both
// products' accumulators (rows × NB scores, rows × HD outputs) in registers,
// at most four.
template <class S>
constexpr int query_rows(int nb, int hd) {
  return std::clamp(S::kAttentionAccumulators / std::max(nb, hd), 1, 4);
}

// One head with NB·kLanes ≥ frames key slots and HD·kLanes = head_dim. Queries
// go in tiles of query_rows (padded with zero rows) so that both products keep
// several independent FMA chains in flight; kᵀ is staged for the scores.
template <class S, int NB, int HD>
void attention_head(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, float scale,
                    float* out, int64_t ld_out) {
  using V = typename S::V;
  constexpr int L = S::kLanes, kKeys = NB * L, kDim = HD * L, kRows = query_rows<S>(NB, HD);
  const int64_t padded_rows = (frames + kRows - 1) / kRows * kRows;
  static constexpr float kZeroRow[kDim] = {};
  alignas(64) float kt[kDim][kKeys];
  alignas(64) float p[kMaxFrames + 4][kMaxFrames];
  for (int d = 0; d < kDim; ++d)
    for (int64_t j = 0; j < kKeys; ++j) kt[d][j] = j < frames ? k[j * ld_qkv + d] : 0.0f;
  const typename S::Mask last = S::first_lanes(frames - (NB - 1) * L);

  for (int64_t i = 0; i < padded_rows; i += kRows) {
    const float* query[kRows];
    for (int r = 0; r < kRows; ++r) query[r] = i + r < frames ? q + (i + r) * ld_qkv : kZeroRow;
    V s[kRows * NB];
    for (int j = 0; j < kRows * NB; ++j) s[j] = S::zero();
    for (int d = 0; d < kDim; ++d) {
      V key[NB];
      for (int b = 0; b < NB; ++b) key[b] = S::load(&kt[d][L * b]);
      for (int r = 0; r < kRows; ++r) {
        const V x = S::set1(query[r][d]);
        for (int b = 0; b < NB; ++b) s[r * NB + b] = S::fmadd(x, key[b], s[r * NB + b]);
      }
    }
    softmax_rows<S, kRows, NB>(s, scale, last, p + i);
  }

  for (int64_t i = 0; i < padded_rows; i += kRows) {
    V o[kRows][HD];
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < HD; ++c) o[r][c] = S::zero();
    for (int64_t j = 0; j < frames; ++j) {
      V value[HD];
      for (int c = 0; c < HD; ++c) value[c] = S::loadu(v + j * ld_qkv + L * c);
      for (int r = 0; r < kRows; ++r) {
        const V x = S::set1(p[i + r][j]);
        for (int c = 0; c < HD; ++c) o[r][c] = S::fmadd(x, value[c], o[r][c]);
      }
    }
    for (int r = 0; r < kRows && i + r < frames; ++r)
      for (int c = 0; c < HD; ++c) S::storeu(out + (i + r) * ld_out + L * c, o[r][c]);
  }
}

using HeadFn = void (*)(const float*, const float*, const float*, int64_t, int64_t, float, float*, int64_t);

// head_table<S>()[key blocks − 1][head_dim / 16 − 1]: head_dim is a multiple of 16.
template <class S, int NB, int... D16>
constexpr std::array<HeadFn, sizeof...(D16)> head_row(std::integer_sequence<int, D16...>) {
  return {attention_head<S, NB, (D16 + 1) * 16 / S::kLanes>...};
}
template <class S, int... NB>
constexpr auto head_table(std::integer_sequence<int, NB...>) {
  constexpr int kDimSteps = static_cast<int>(kMaxHeadDim / 16);
  return std::array<std::array<HeadFn, kDimSteps>, sizeof...(NB)>{
      head_row<S, NB + 1>(std::make_integer_sequence<int, kDimSteps>{})...};
}

template <class S>
void attention(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, int64_t head_dim,
               float scale, float* out, int64_t ld_out) {
  static constexpr auto table = head_table<S>(std::make_integer_sequence<int, kMaxFrames / S::kLanes>{});
  table[(frames + S::kLanes - 1) / S::kLanes - 1][head_dim / 16 - 1](q, k, v, ld_qkv, frames, scale, out, ld_out);
}

// The table of S's kernels (one per instruction set: S is its own type).
template <class S>
const KernelSet& kernel_table(const char* name, Isa isa) {
  static const KernelSet set{name, isa, gemm<S>, layer_norm<S>, attention<S>};
  return set;
}

}  // namespace c2g2::sampler::kernels::simd
