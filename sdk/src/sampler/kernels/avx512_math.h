// Vector exp and exact-GELU for the AVX-512 kernels, accurate to a few float
// ulps (libtorch's own vector versions are within one or two ulps), so the
// fast predictor stays within rounding of the module. Include only from
// translation units compiled for AVX-512.
#pragma once

#include <immintrin.h>

namespace c2g2::sampler::kernels::avx512 {

// e^x = 2^n·e^r with n = round(x·log2 e) and |r| ≤ ln2/2, where the Taylor
// series to r^7 is already below float rounding (r^8/8! < 6e-9). ln 2 is split
// in two (Cody–Waite) so that r keeps its low bits.
inline __m512 exp(__m512 x) {
  x = _mm512_max_ps(x, _mm512_set1_ps(-104.0f));  // e^-104 is below the float range
  x = _mm512_min_ps(x, _mm512_set1_ps(88.7f));
  const __m512 n = _mm512_roundscale_ps(_mm512_mul_ps(x, _mm512_set1_ps(1.44269504088896341f)),
                                        _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m512 r = _mm512_fnmadd_ps(n, _mm512_set1_ps(0.693145751953125f), x);
  r = _mm512_fnmadd_ps(n, _mm512_set1_ps(1.42860682030941723212e-6f), r);
  __m512 p = _mm512_set1_ps(1.0f / 5040.0f);
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 720.0f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 120.0f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 24.0f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 6.0f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(0.5f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f));
  return _mm512_scalef_ps(p, n);
}

// erfc(z) for z ≥ 0 as t·exp(−z² + P(t)), t = 1/(1 + z/2), with the
// Chebyshev-fitted coefficients of Numerical Recipes' erfcc (fractional error
// below 1.2e-7 for every z).
inline __m512 erfc_nonnegative(__m512 z) {
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 t = _mm512_div_ps(one, _mm512_fmadd_ps(z, _mm512_set1_ps(0.5f), one));
  __m512 p = _mm512_set1_ps(0.17087277f);
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(-0.82215223f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(1.48851587f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(-1.13520398f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(0.27886807f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(-0.18628806f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(0.09678418f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(0.37409196f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(1.00002368f));
  p = _mm512_fmadd_ps(p, t, _mm512_set1_ps(-1.26551223f));
  return _mm512_mul_ps(t, exp(_mm512_fnmadd_ps(z, z, p)));
}

// GELU(x) = x·Φ(x) with Φ(x) = ½·erfc(−x/√2), evaluated through erfc(|x|/√2)
// so that neither tail loses precision to cancellation.
inline __m512 gelu(__m512 x) {
  const __m512 z = _mm512_mul_ps(_mm512_abs_ps(x), _mm512_set1_ps(0.70710678118654752f));
  const __m512 half_tail = _mm512_mul_ps(erfc_nonnegative(z), _mm512_set1_ps(0.5f));
  const __mmask16 positive = _mm512_cmp_ps_mask(x, _mm512_setzero_ps(), _CMP_GT_OQ);
  const __m512 phi = _mm512_mask_sub_ps(half_tail, positive, _mm512_set1_ps(1.0f), half_tail);
  return _mm512_mul_ps(x, phi);
}

}  // namespace c2g2::sampler::kernels::avx512
