// The AVX-512 primitives that simd_math.h and simd_kernels.h are written in:
// 16 floats a register, 32 registers. Include only from translation units
// compiled for AVX-512F.
#pragma once

#include <immintrin.h>

#include <cstdint>

namespace c2g2::sampler::kernels::avx512 {

struct Simd {
  using V = __m512;
  using Mask = __mmask16;
  static constexpr int kLanes = 16;
  // GEMM tile: 12 rows × 2 registers = 24 accumulators, GELU finished four
  // rows (8 registers) at a time.
  static constexpr int kTileRows = 12;
  static constexpr int kGeluRows = 4;
  // Accumulators the attention products may keep (a query tile of four rows).
  static constexpr int kAttentionAccumulators = 16;

  static V zero() { return _mm512_setzero_ps(); }
  static V set1(float x) { return _mm512_set1_ps(x); }
  static V load(const float* p) { return _mm512_load_ps(p); }
  static V loadu(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V x) { _mm512_store_ps(p, x); }
  static void storeu(float* p, V x) { _mm512_storeu_ps(p, x); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V fmadd(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }   // a·b + c
  static V fnmadd(V a, V b, V c) { return _mm512_fnmadd_ps(a, b, c); } // c − a·b
  static V max(V a, V b) { return _mm512_max_ps(a, b); }
  static V min(V a, V b) { return _mm512_min_ps(a, b); }
  static V abs(V x) { return _mm512_abs_ps(x); }
  static V round(V x) { return _mm512_roundscale_ps(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
  // p·2^n for whole n.
  static V scale(V p, V n) { return _mm512_scalef_ps(p, n); }
  // 1/q, q ≥ 1: the 14-bit estimate and one Newton step (error ~2^-28).
  static V reciprocal(V q) {
    const V t = _mm512_rcp14_ps(q);
    return _mm512_fmadd_ps(t, _mm512_fnmadd_ps(q, t, _mm512_set1_ps(1.0f)), t);
  }
  // x > 0 ? a : b, lane by lane.
  static V where_positive(V x, V a, V b) {
    return _mm512_mask_mov_ps(b, _mm512_cmp_ps_mask(x, _mm512_setzero_ps(), _CMP_GT_OQ), a);
  }
  static float sum(V x) { return _mm512_reduce_add_ps(x); }
  static float max_lane(V x) { return _mm512_reduce_max_ps(x); }
  // Lanes [0, count), count ≤ 16.
  static Mask first_lanes(int64_t count) { return static_cast<Mask>((1u << count) - 1u); }
  static V keep(Mask m, V x, V fill) { return _mm512_mask_mov_ps(fill, m, x); }  // m ? x : fill
};

}  // namespace c2g2::sampler::kernels::avx512
