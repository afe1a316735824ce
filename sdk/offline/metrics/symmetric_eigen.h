// Eigen decomposition of a real symmetric matrix by the cyclic Jacobi method
// in round-robin order (each round's rotations are disjoint and applied
// together along memory), in float64: A = V·diag(λ)·Vᵀ with V orthogonal.
// Jacobi is slower than tridiagonal QR (about 2 s at 512 × 512 on one core)
// but short, needs no LAPACK and is accurate to about 1e-14·‖A‖: what the
// Fréchet distance needs for covariances of at most a few hundred features.
#pragma once

#include <cstdint>
#include <vector>

namespace c2g2::metrics {

struct SymmetricEigen {
  int64_t size = 0;
  std::vector<double> values;   // ascending
  std::vector<double> vectors;  // size × size row-major; row i is the unit eigenvector of values[i]
};

// `matrix`: size × size row-major. Errors (kInvalidArgument): size < 1, a
// non-finite entry, or entries a_ij and a_ji that differ by more than
// 1e-10·max|a| (not symmetric); within that the two are averaged.
SymmetricEigen symmetric_eigen(const double* matrix, int64_t size);

}  // namespace c2g2::metrics
