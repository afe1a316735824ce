// The AVX2 + FMA primitives that simd_math.h and simd_kernels.h are written
// in: 8 floats a register, 16 registers. AVX2 has no exponent scaling, no
// accurate reciprocal estimate and no mask registers; they are built here
// from integer and blend operations. Include only from translation units
// compiled for AVX2 and FMA.
#pragma once

#include <immintrin.h>

#include <cstdint>

namespace c2g2::sampler::kernels::avx2 {

struct Simd {
  using V = __m256;
  using Mask = __m256;  // all-ones lanes
  static constexpr int kLanes = 8;
  // GEMM tile: 3 rows × 4 registers = 12 accumulators, the weights and the
  // broadcast fill the 16 (2 and 4 rows measured 20% and 45% slower a guided
  // step on Zen 5); GELU finished two rows (8 registers) at a time.
  static constexpr int kTileRows = 3;
  static constexpr int kGeluRows = 2;
  // Accumulators the attention products may keep (the query tile shrinks as
  // frames and head width grow).
  static constexpr int kAttentionAccumulators = 12;

  static V zero() { return _mm256_setzero_ps(); }
  static V set1(float x) { return _mm256_set1_ps(x); }
  static V load(const float* p) { return _mm256_load_ps(p); }
  static V loadu(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, V x) { _mm256_store_ps(p, x); }
  static void storeu(float* p, V x) { _mm256_storeu_ps(p, x); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V fmadd(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }   // a·b + c
  static V fnmadd(V a, V b, V c) { return _mm256_fnmadd_ps(a, b, c); } // c − a·b
  static V max(V a, V b) { return _mm256_max_ps(a, b); }
  static V min(V a, V b) { return _mm256_min_ps(a, b); }
  static V abs(V x) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x); }
  static V round(V x) { return _mm256_round_ps(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
  // p·2^n for whole n in [−150, 128] (exp's range), p in [0.7, 1.5]: 2^n as
  // two factors 2^h·2^(n−h), h = ⌊n/2⌋, each a normal float built in the
  // exponent bits, so that a subnormal result is rounded once, as by scalef.
  static V scale(V p, V n) {
    const __m256i whole = _mm256_cvtps_epi32(n), half = _mm256_srai_epi32(whole, 1), bias = _mm256_set1_epi32(127);
    const V first = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(half, bias), 23));
    const V second =
        _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(_mm256_sub_epi32(whole, half), bias), 23));
    return _mm256_mul_ps(_mm256_mul_ps(p, first), second);
  }
  // 1/q, correctly rounded: rcp_ps's 12 bits would need two Newton steps.
  static V reciprocal(V q) { return _mm256_div_ps(_mm256_set1_ps(1.0f), q); }
  // x > 0 ? a : b, lane by lane.
  static V where_positive(V x, V a, V b) { return _mm256_blendv_ps(b, a, _mm256_cmp_ps(x, zero(), _CMP_GT_OQ)); }
  static float sum(V x) {
    __m128 s = _mm_add_ps(_mm256_castps256_ps128(x), _mm256_extractf128_ps(x, 1));
    s = _mm_add_ps(s, _mm_movehl_ps(s, s));
    return _mm_cvtss_f32(_mm_add_ss(s, _mm_movehdup_ps(s)));
  }
  static float max_lane(V x) {
    __m128 m = _mm_max_ps(_mm256_castps256_ps128(x), _mm256_extractf128_ps(x, 1));
    m = _mm_max_ps(m, _mm_movehl_ps(m, m));
    return _mm_cvtss_f32(_mm_max_ss(m, _mm_movehdup_ps(m)));
  }
  // Lanes [0, count), count ≤ 8.
  static Mask first_lanes(int64_t count) {
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    return _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(count)), lane));
  }
  static V keep(Mask m, V x, V fill) { return _mm256_blendv_ps(fill, x, m); }  // m ? x : fill
};

}  // namespace c2g2::sampler::kernels::avx2
