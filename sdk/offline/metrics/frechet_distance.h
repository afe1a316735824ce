// The Fréchet distance between two sets of feature vectors, the last step of
// the Fréchet Gesture Distance (FGD, reference spec §9.3): each set is taken as
// a Gaussian with its column means μ and sample covariance Σ (N − 1
// denominator), and
//
//   FD = ‖μ_g − μ_r‖² + tr Σ_g + tr Σ_r − 2 tr √(Σ_g Σ_r).
//
// The official code takes scipy's sqrtm of the (non-symmetric) product and
// keeps the real part. Here tr √(Σ_g Σ_r) = Σᵢ √λᵢ of the symmetric PSD
// matrix √Σ_r · Σ_g · √Σ_r (the same eigenvalues), from two symmetric eigen
// decompositions in float64: no complex numbers, and singular covariances
// (fewer samples than features) need no special case because eigenvalues
// below zero by rounding are clamped to 0. The official retry with 1e-6·I
// added to both covariances exists for sqrtm's failure on such matrices,
// which this route does not have, so it is not repeated (docs/metrics.md).
#pragma once

#include <cstdint>
#include <vector>

namespace c2g2::metrics {

// What the distance needs of one feature set, so that the statistics of the
// real data can be computed once and reused for every model evaluated.
struct FeatureStatistics {
  int64_t count = 0;               // samples N
  int64_t dims = 0;                // features F
  std::vector<double> mean;        // F
  std::vector<double> covariance;  // F × F row-major, N − 1 denominator
};

// `features`: rows × dims row-major, one sample per row. Means and the
// mean-centred covariance are accumulated in float64. Errors
// (kInvalidArgument): rows < 2, dims < 1, a non-finite value (named by row
// and column).
FeatureStatistics feature_statistics(const float* features, int64_t rows, int64_t dims);
FeatureStatistics feature_statistics(const double* features, int64_t rows, int64_t dims);

// Errors (kInvalidArgument): count < 2, differing dims, array sizes that do
// not match dims, non-finite statistics, or a distance that overflows.
double frechet_distance(const FeatureStatistics& generated, const FeatureStatistics& real);

// Both steps for two feature sets of `dims` columns.
double frechet_distance(const float* generated, int64_t generated_rows, const float* real, int64_t real_rows,
                        int64_t dims);
double frechet_distance(const double* generated, int64_t generated_rows, const double* real, int64_t real_rows,
                        int64_t dims);

}  // namespace c2g2::metrics
