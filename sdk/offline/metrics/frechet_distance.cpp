#include "metrics/frechet_distance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "metrics/symmetric_eigen.h"

namespace c2g2::metrics {
namespace {

// Rows per block of the covariance: the centred block (float64) stays in the
// L2 cache and each covariance row in L1 while the block passes over it.
constexpr size_t kCovarianceBlockRows = 64;

template <typename T>
FeatureStatistics statistics_of(const T* features, int64_t rows, int64_t dims) {
  if (rows < 2)
    fail(ErrorCode::kInvalidArgument, "feature statistics: need at least 2 samples for a covariance, got " +
                                          std::to_string(rows));
  if (dims < 1) fail(ErrorCode::kInvalidArgument, "feature statistics: dims must be positive, got " + std::to_string(dims));
  const size_t n = size_t(rows), f = size_t(dims);
  FeatureStatistics s;
  s.count = rows;
  s.dims = dims;
  s.mean.assign(f, 0.0);
  for (size_t r = 0; r < n; ++r)
    for (size_t c = 0; c < f; ++c) {
      const double v = double(features[r * f + c]);
      if (!std::isfinite(v))
        fail(ErrorCode::kInvalidArgument, "feature statistics: feature " + std::to_string(c) + " of sample " +
                                              std::to_string(r) + " is not finite");
      s.mean[c] += v;
    }
  for (double& m : s.mean) m /= double(n);

  // Centred first (two passes), so large means cost no precision.
  s.covariance.assign(f * f, 0.0);
  std::vector<double> block(kCovarianceBlockRows * f);
  for (size_t r0 = 0; r0 < n; r0 += kCovarianceBlockRows) {
    const size_t b = std::min(kCovarianceBlockRows, n - r0);
    for (size_t k = 0; k < b; ++k)
      for (size_t c = 0; c < f; ++c) block[k * f + c] = double(features[(r0 + k) * f + c]) - s.mean[c];
    for (size_t i = 0; i < f; ++i) {
      double* row = s.covariance.data() + i * f;
      for (size_t k = 0; k < b; ++k) {
        const double* x = block.data() + k * f;
        const double xi = x[i];
        for (size_t j = i; j < f; ++j) row[j] += xi * x[j];
      }
    }
  }
  const double denominator = double(n - 1);
  for (size_t i = 0; i < f; ++i)
    for (size_t j = i; j < f; ++j) {
      s.covariance[i * f + j] /= denominator;
      s.covariance[j * f + i] = s.covariance[i * f + j];
    }
  return s;
}

void check_statistics(const FeatureStatistics& s, const char* which) {
  const std::string name = std::string("frechet_distance: the ") + which + " statistics";
  if (s.count < 2) fail(ErrorCode::kInvalidArgument, name + " need at least 2 samples, got " + std::to_string(s.count));
  if (s.dims < 1) fail(ErrorCode::kInvalidArgument, name + " have no features");
  const size_t f = size_t(s.dims);
  if (s.mean.size() != f || s.covariance.size() != f * f)
    fail(ErrorCode::kInvalidArgument, name + " need " + std::to_string(f) + " means and " + std::to_string(f * f) +
                                          " covariance entries, got " + std::to_string(s.mean.size()) + " and " +
                                          std::to_string(s.covariance.size()));
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!std::all_of(s.mean.begin(), s.mean.end(), finite) ||
      !std::all_of(s.covariance.begin(), s.covariance.end(), finite))
    fail(ErrorCode::kInvalidArgument, name + " contain a non-finite value");
}

// tr √(A·B) for symmetric PSD A and B (f × f). With B = Wᵀ·D·W (rows of W
// its eigenvectors), √B·A·√B is orthogonally similar to D^½·(W·A·Wᵀ)·D^½,
// which has the eigenvalues of A·B and costs two products instead of four.
double trace_sqrt_product(const std::vector<double>& a, const std::vector<double>& b, size_t f) {
  const SymmetricEigen eb = symmetric_eigen(b.data(), int64_t(f));
  const std::vector<double>& w = eb.vectors;
  std::vector<double> wa(f * f, 0.0);  // W·A
  for (size_t i = 0; i < f; ++i)
    for (size_t k = 0; k < f; ++k) {
      const double wik = w[i * f + k];
      const double* ak = a.data() + k * f;
      double* out = wa.data() + i * f;
      for (size_t j = 0; j < f; ++j) out[j] += wik * ak[j];
    }
  std::vector<double> root(f);
  for (size_t i = 0; i < f; ++i) root[i] = std::sqrt(std::max(eb.values[i], 0.0));
  std::vector<double> m(f * f);
  for (size_t i = 0; i < f; ++i)
    for (size_t j = i; j < f; ++j) {
      double dot = 0.0;  // (W·A·Wᵀ)_ij, the upper triangle mirrored so m is exactly symmetric
      for (size_t k = 0; k < f; ++k) dot += wa[i * f + k] * w[j * f + k];
      m[i * f + j] = m[j * f + i] = root[i] * dot * root[j];
    }
  double trace = 0.0;
  for (double lambda : symmetric_eigen(m.data(), int64_t(f)).values) trace += std::sqrt(std::max(lambda, 0.0));
  return trace;
}

}  // namespace

FeatureStatistics feature_statistics(const float* features, int64_t rows, int64_t dims) {
  return statistics_of(features, rows, dims);
}

FeatureStatistics feature_statistics(const double* features, int64_t rows, int64_t dims) {
  return statistics_of(features, rows, dims);
}

double frechet_distance(const FeatureStatistics& generated, const FeatureStatistics& real) {
  check_statistics(generated, "generated");
  check_statistics(real, "real");
  if (generated.dims != real.dims)
    fail(ErrorCode::kInvalidArgument, "frechet_distance: the generated features have " +
                                          std::to_string(generated.dims) + " dims, the real ones " +
                                          std::to_string(real.dims));
  const size_t f = size_t(generated.dims);
  double mean_term = 0.0, trace_g = 0.0, trace_r = 0.0;
  for (size_t i = 0; i < f; ++i) {
    const double d = generated.mean[i] - real.mean[i];
    mean_term += d * d;
    trace_g += generated.covariance[i * f + i];
    trace_r += real.covariance[i * f + i];
  }
  const double distance =
      mean_term + trace_g + trace_r - 2.0 * trace_sqrt_product(generated.covariance, real.covariance, f);
  if (!std::isfinite(distance))
    fail(ErrorCode::kInvalidArgument, "frechet_distance: the distance overflows (features too large)");
  return distance;
}

double frechet_distance(const float* generated, int64_t generated_rows, const float* real, int64_t real_rows,
                        int64_t dims) {
  return frechet_distance(feature_statistics(generated, generated_rows, dims), feature_statistics(real, real_rows, dims));
}

double frechet_distance(const double* generated, int64_t generated_rows, const double* real, int64_t real_rows,
                        int64_t dims) {
  return frechet_distance(feature_statistics(generated, generated_rows, dims), feature_statistics(real, real_rows, dims));
}

}  // namespace c2g2::metrics
