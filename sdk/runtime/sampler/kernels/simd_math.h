// Vector exp and exact GELU, written once over an instruction set's
// primitives S (avx2_math.h, avx512_math.h) and accurate to a few float ulps
// (libtorch's own vector versions are within one or two), so the fast
// predictor stays within rounding of the module. Include only from
// translation units compiled for S's instruction set: every function here is
// a template over S, so no instantiation is shared between them.
//
// Both work on N registers at once, one step for all N before the next: their
// dependency chains are ~100 cycles deep, and the core only overlaps
// independent registers that sit close together in the instruction stream.
#pragma once

namespace c2g2::sampler::kernels::simd {

// e^x = 2^n·e^r with n = round(x·log2 e) and |r| ≤ ln2/2, where the Taylor
// series to r^7 is already below float rounding (r^8/8! < 6e-9). ln 2 is split
// in two (Cody–Waite) so that r keeps its low bits. The polynomial goes by
// Estrin's scheme, shallower than Horner's.
template <class S, int N>
inline void exp(typename S::V (&x)[N]) {
  using V = typename S::V;
  const V one = S::set1(1.0f);
  V n[N], r[N], r2[N], r4[N], lo[N], hi[N];
  for (int i = 0; i < N; ++i) {
    x[i] = S::max(x[i], S::set1(-104.0f));  // e^-104 is below the float range
    x[i] = S::min(x[i], S::set1(88.7f));
  }
  for (int i = 0; i < N; ++i) n[i] = S::round(S::mul(x[i], S::set1(1.44269504088896341f)));
  for (int i = 0; i < N; ++i) r[i] = S::fnmadd(n[i], S::set1(0.693145751953125f), x[i]);
  for (int i = 0; i < N; ++i) r[i] = S::fnmadd(n[i], S::set1(1.42860682030941723212e-6f), r[i]);
  for (int i = 0; i < N; ++i) r2[i] = S::mul(r[i], r[i]);
  for (int i = 0; i < N; ++i) {
    lo[i] = S::fmadd(r2[i], S::fmadd(r[i], S::set1(1.0f / 6.0f), S::set1(0.5f)), S::add(r[i], one));
    hi[i] = S::fmadd(r[i], S::set1(1.0f / 120.0f), S::set1(1.0f / 24.0f));
  }
  for (int i = 0; i < N; ++i) r4[i] = S::mul(r2[i], r2[i]);
  for (int i = 0; i < N; ++i)
    hi[i] = S::fmadd(r2[i], S::fmadd(r[i], S::set1(1.0f / 5040.0f), S::set1(1.0f / 720.0f)), hi[i]);
  for (int i = 0; i < N; ++i) x[i] = S::scale(S::fmadd(r4[i], hi[i], lo[i]), n[i]);
}

// GELU(x) = x·Φ(x) with Φ(x) = ½·erfc(−x/√2), evaluated through erfc(|x|/√2)
// so that neither tail loses precision to cancellation. erfc(z), z ≥ 0, is
// t·exp(−z² + P(t)) with t = 1/(1 + z/2) and the Chebyshev-fitted degree-9 P of
// Numerical Recipes' erfcc (fractional error below 1.2e-7 for every z).
template <class S, int N>
inline void gelu(typename S::V (&x)[N]) {
  using V = typename S::V;
  const V one = S::set1(1.0f);
  V z[N], t[N], t2[N], t4[N], p[N], q[N];
  for (int i = 0; i < N; ++i) z[i] = S::mul(S::abs(x[i]), S::set1(0.70710678118654752f));
  for (int i = 0; i < N; ++i) q[i] = S::fmadd(z[i], S::set1(0.5f), one);
  for (int i = 0; i < N; ++i) t[i] = S::reciprocal(q[i]);
  for (int i = 0; i < N; ++i) t2[i] = S::mul(t[i], t[i]);
  for (int i = 0; i < N; ++i) {
    p[i] = S::fmadd(t2[i], S::fmadd(t[i], S::set1(0.09678418f), S::set1(0.37409196f)),
                    S::fmadd(t[i], S::set1(1.00002368f), S::set1(-1.26551223f)));
    q[i] = S::fmadd(t2[i], S::fmadd(t[i], S::set1(1.48851587f), S::set1(-1.13520398f)),
                    S::fmadd(t[i], S::set1(0.27886807f), S::set1(-0.18628806f)));
  }
  for (int i = 0; i < N; ++i) t4[i] = S::mul(t2[i], t2[i]);
  for (int i = 0; i < N; ++i) p[i] = S::fmadd(t4[i], q[i], p[i]);
  for (int i = 0; i < N; ++i)
    q[i] = S::mul(S::mul(t4[i], t4[i]), S::fmadd(t[i], S::set1(0.17087277f), S::set1(-0.82215223f)));
  for (int i = 0; i < N; ++i) p[i] = S::sub(S::add(p[i], q[i]), S::mul(z[i], z[i]));
  exp<S>(p);
  // ½·erfc(|x|/√2) is Φ(−|x|); Φ(x) = 1 − Φ(−x) for x > 0.
  for (int i = 0; i < N; ++i) {
    const V tail = S::mul(S::mul(t[i], p[i]), S::set1(0.5f));
    x[i] = S::mul(x[i], S::where_positive(x[i], S::sub(one, tail), tail));
  }
}

}  // namespace c2g2::sampler::kernels::simd
