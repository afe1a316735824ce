// Vector exp and exact GELU for the AVX-512 kernels, accurate to a few float
// ulps (libtorch's own vector versions are within one or two), so the fast
// predictor stays within rounding of the module. Include only from translation
// units compiled for AVX-512.
//
// Both work on N registers at once, one step for all N before the next: their
// dependency chains are ~100 cycles deep, and the core only overlaps
// independent registers that sit close together in the instruction stream.
#pragma once

#include <immintrin.h>

namespace c2g2::sampler::kernels::avx512 {

// e^x = 2^n·e^r with n = round(x·log2 e) and |r| ≤ ln2/2, where the Taylor
// series to r^7 is already below float rounding (r^8/8! < 6e-9). ln 2 is split
// in two (Cody–Waite) so that r keeps its low bits. The polynomial goes by
// Estrin's scheme, shallower than Horner's.
template <int N>
inline void exp(__m512 (&x)[N]) {
  const __m512 one = _mm512_set1_ps(1.0f);
  __m512 n[N], r[N], r2[N], r4[N], lo[N], hi[N];
  for (int i = 0; i < N; ++i) {
    x[i] = _mm512_max_ps(x[i], _mm512_set1_ps(-104.0f));  // e^-104 is below the float range
    x[i] = _mm512_min_ps(x[i], _mm512_set1_ps(88.7f));
  }
  for (int i = 0; i < N; ++i)
    n[i] = _mm512_roundscale_ps(_mm512_mul_ps(x[i], _mm512_set1_ps(1.44269504088896341f)),
                                _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  for (int i = 0; i < N; ++i) r[i] = _mm512_fnmadd_ps(n[i], _mm512_set1_ps(0.693145751953125f), x[i]);
  for (int i = 0; i < N; ++i) r[i] = _mm512_fnmadd_ps(n[i], _mm512_set1_ps(1.42860682030941723212e-6f), r[i]);
  for (int i = 0; i < N; ++i) r2[i] = _mm512_mul_ps(r[i], r[i]);
  for (int i = 0; i < N; ++i) {
    lo[i] = _mm512_fmadd_ps(r2[i], _mm512_fmadd_ps(r[i], _mm512_set1_ps(1.0f / 6.0f), _mm512_set1_ps(0.5f)),
                            _mm512_add_ps(r[i], one));
    hi[i] = _mm512_fmadd_ps(r[i], _mm512_set1_ps(1.0f / 120.0f), _mm512_set1_ps(1.0f / 24.0f));
  }
  for (int i = 0; i < N; ++i) r4[i] = _mm512_mul_ps(r2[i], r2[i]);
  for (int i = 0; i < N; ++i)
    hi[i] = _mm512_fmadd_ps(
        r2[i], _mm512_fmadd_ps(r[i], _mm512_set1_ps(1.0f / 5040.0f), _mm512_set1_ps(1.0f / 720.0f)), hi[i]);
  for (int i = 0; i < N; ++i) x[i] = _mm512_scalef_ps(_mm512_fmadd_ps(r4[i], hi[i], lo[i]), n[i]);
}

// GELU(x) = x·Φ(x) with Φ(x) = ½·erfc(−x/√2), evaluated through erfc(|x|/√2)
// so that neither tail loses precision to cancellation. erfc(z), z ≥ 0, is
// t·exp(−z² + P(t)) with t = 1/(1 + z/2) and the Chebyshev-fitted degree-9 P of
// Numerical Recipes' erfcc (fractional error below 1.2e-7 for every z).
template <int N>
inline void gelu(__m512 (&x)[N]) {
  const __m512 one = _mm512_set1_ps(1.0f);
  __m512 z[N], t[N], t2[N], t4[N], p[N], q[N];
  for (int i = 0; i < N; ++i) z[i] = _mm512_mul_ps(_mm512_abs_ps(x[i]), _mm512_set1_ps(0.70710678118654752f));
  // t = 1/d by the 14-bit estimate and one Newton step (error ~2^-28).
  for (int i = 0; i < N; ++i) q[i] = _mm512_fmadd_ps(z[i], _mm512_set1_ps(0.5f), one);
  for (int i = 0; i < N; ++i) t[i] = _mm512_rcp14_ps(q[i]);
  for (int i = 0; i < N; ++i) t[i] = _mm512_fmadd_ps(t[i], _mm512_fnmadd_ps(q[i], t[i], one), t[i]);
  for (int i = 0; i < N; ++i) t2[i] = _mm512_mul_ps(t[i], t[i]);
  for (int i = 0; i < N; ++i) {
    p[i] = _mm512_fmadd_ps(t2[i], _mm512_fmadd_ps(t[i], _mm512_set1_ps(0.09678418f), _mm512_set1_ps(0.37409196f)),
                           _mm512_fmadd_ps(t[i], _mm512_set1_ps(1.00002368f), _mm512_set1_ps(-1.26551223f)));
    q[i] = _mm512_fmadd_ps(t2[i], _mm512_fmadd_ps(t[i], _mm512_set1_ps(1.48851587f), _mm512_set1_ps(-1.13520398f)),
                           _mm512_fmadd_ps(t[i], _mm512_set1_ps(0.27886807f), _mm512_set1_ps(-0.18628806f)));
  }
  for (int i = 0; i < N; ++i) t4[i] = _mm512_mul_ps(t2[i], t2[i]);
  for (int i = 0; i < N; ++i) p[i] = _mm512_fmadd_ps(t4[i], q[i], p[i]);
  for (int i = 0; i < N; ++i)
    q[i] = _mm512_mul_ps(_mm512_mul_ps(t4[i], t4[i]),
                         _mm512_fmadd_ps(t[i], _mm512_set1_ps(0.17087277f), _mm512_set1_ps(-0.82215223f)));
  for (int i = 0; i < N; ++i) p[i] = _mm512_sub_ps(_mm512_add_ps(p[i], q[i]), _mm512_mul_ps(z[i], z[i]));
  exp(p);
  // ½·erfc(|x|/√2) is Φ(−|x|); Φ(x) = 1 − Φ(−x) for x > 0.
  for (int i = 0; i < N; ++i) {
    const __m512 tail = _mm512_mul_ps(_mm512_mul_ps(t[i], p[i]), _mm512_set1_ps(0.5f));
    const __mmask16 positive = _mm512_cmp_ps_mask(x[i], _mm512_setzero_ps(), _CMP_GT_OQ);
    x[i] = _mm512_mul_ps(x[i], _mm512_mask_sub_ps(tail, positive, one, tail));
  }
}

}  // namespace c2g2::sampler::kernels::avx512
