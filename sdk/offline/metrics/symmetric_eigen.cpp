#include "metrics/symmetric_eigen.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>

#include "core/error.h"

namespace c2g2::metrics {
namespace {

constexpr int kMaxSweeps = 60;  // Jacobi converges quadratically; 10–15 sweeps are typical

struct Rotation {
  size_t p, q;
  double c, s, t;
  double app, aqq, apq;  // the 2 × 2 block before the rotation
};

// The rotation that zeroes a(p, q): the smaller of the two angles (Golub &
// Van Loan §8.5), or none when a(p, q) is negligible. An entry below ε of its
// diagonal pair's geometric mean cannot move the eigenvalues beyond rounding
// (this keeps small eigenvalues of PSD matrices relatively accurate); the
// floor ends the sweeps when diagonal entries are zero.
bool plan_rotation(const std::vector<double>& a, size_t n, size_t p, size_t q, double floor, Rotation& r) {
  r.p = p;
  r.q = q;
  r.app = a[p * n + p];
  r.aqq = a[q * n + q];
  r.apq = a[p * n + q];
  const double off = std::fabs(r.apq);
  if (off <= floor || off <= DBL_EPSILON * std::sqrt(std::fabs(r.app)) * std::sqrt(std::fabs(r.aqq))) return false;
  const double theta = (r.aqq - r.app) / (2.0 * r.apq);
  r.t = std::copysign(1.0, theta) / (std::fabs(theta) + std::hypot(theta, 1.0));
  r.c = 1.0 / std::sqrt(r.t * r.t + 1.0);
  r.s = r.t * r.c;
  return true;
}

// x' = c·x − s·y, y' = s·x + c·y along two rows.
void rotate_rows(double* x, double* y, size_t n, double c, double s) {
  for (size_t k = 0; k < n; ++k) {
    const double u = x[k], v = y[k];
    x[k] = c * u - s * v;
    y[k] = s * u + c * v;
  }
}

// Disjoint rotations commute, so a round applies them together: Jᵀ·A row
// pair by row pair, then ·J within each row, both passes along memory; w
// holds the eigenvectors as rows (w = Vᵀ).
void apply_round(std::vector<double>& a, std::vector<double>& w, size_t n, const std::vector<Rotation>& round) {
  for (const Rotation& r : round) {
    rotate_rows(a.data() + r.p * n, a.data() + r.q * n, n, r.c, r.s);
    rotate_rows(w.data() + r.p * n, w.data() + r.q * n, n, r.c, r.s);
  }
  for (size_t k = 0; k < n; ++k) {
    double* row = a.data() + k * n;
    for (const Rotation& r : round) {
      const double u = row[r.p], v = row[r.q];
      row[r.p] = r.c * u - r.s * v;
      row[r.q] = r.s * u + r.c * v;
    }
  }
  // The rotated 2 × 2 blocks exactly, instead of their rounded products.
  for (const Rotation& r : round) {
    a[r.p * n + r.p] = r.app - r.t * r.apq;
    a[r.q * n + r.q] = r.aqq + r.t * r.apq;
    a[r.p * n + r.q] = a[r.q * n + r.p] = 0.0;
  }
}

}  // namespace

SymmetricEigen symmetric_eigen(const double* matrix, int64_t size) {
  if (size < 1) fail(ErrorCode::kInvalidArgument, "symmetric_eigen: size must be positive, got " + std::to_string(size));
  const size_t n = static_cast<size_t>(size);
  double scale = 0.0;
  for (size_t i = 0; i < n * n; ++i) {
    if (!std::isfinite(matrix[i]))
      fail(ErrorCode::kInvalidArgument, "symmetric_eigen: entry (" + std::to_string(i / n) + ", " +
                                            std::to_string(i % n) + ") is not finite");
    scale = std::max(scale, std::fabs(matrix[i]));
  }
  std::vector<double> a(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const double x = matrix[i * n + j], y = matrix[j * n + i];
      if (std::fabs(x - y) > 1e-10 * scale)
        fail(ErrorCode::kInvalidArgument, "symmetric_eigen: the matrix is not symmetric at (" + std::to_string(i) +
                                              ", " + std::to_string(j) + ")");
      a[i * n + j] = 0.5 * (x + y);
    }
  std::vector<double> w(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) w[i * n + i] = 1.0;

  // Cyclic sweeps in round-robin order: with m = n rounded up to even (the
  // extra index a dummy), round r pairs m−1 with r and (r+k) with (r−k) mod
  // m−1, so every pair comes once per sweep and the pairs of a round are disjoint.
  const double floor = DBL_EPSILON * DBL_EPSILON * scale;
  const size_t m = n + n % 2;
  std::vector<Rotation> round;
  round.reserve(m / 2);
  bool converged = false;
  for (int sweep = 0; sweep < kMaxSweeps && !converged; ++sweep) {
    converged = true;
    for (size_t r = 0; r + 1 < m; ++r) {
      round.clear();
      for (size_t k = 0; k < m / 2; ++k) {
        size_t p = k == 0 ? m - 1 : (r + k) % (m - 1), q = (r + m - 1 - k) % (m - 1);
        if (p > q) std::swap(p, q);
        Rotation rotation;
        if (q < n && plan_rotation(a, n, p, q, floor, rotation)) round.push_back(rotation);
      }
      if (round.empty()) continue;
      converged = false;
      apply_round(a, w, n, round);
    }
    // The two passes round a(i, j) and a(j, i) differently; keep A symmetric.
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) a[i * n + j] = a[j * n + i] = 0.5 * (a[i * n + j] + a[j * n + i]);
  }
  if (!converged)
    fail(ErrorCode::kInternal, "symmetric_eigen: no convergence after " + std::to_string(kMaxSweeps) + " sweeps");

  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return a[i * n + i] < a[j * n + j]; });
  SymmetricEigen result;
  result.size = size;
  result.values.resize(n);
  result.vectors.resize(n * n);
  for (size_t i = 0; i < n; ++i) {
    result.values[i] = a[order[i] * n + order[i]];
    std::copy_n(w.begin() + ptrdiff_t(order[i] * n), n, result.vectors.begin() + ptrdiff_t(i * n));
  }
  return result;
}

}  // namespace c2g2::metrics
