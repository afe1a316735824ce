// The Fréchet distance (FGD's last step) and its Jacobi eigen solver, checked
// against closed forms and against computations made here by other methods.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "metrics/frechet_distance.h"
#include "metrics/symmetric_eigen.h"

namespace c2g2::metrics {
namespace {

using Matrix = std::vector<double>;  // n × n row-major

Matrix multiply(const Matrix& a, const Matrix& b, size_t n) {
  Matrix c(n * n, 0.0);
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < n; ++j) c[i * n + j] += a[i * n + k] * b[k * n + j];
  return c;
}

Matrix transpose(const Matrix& a, size_t n) {
  Matrix t(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) t[j * n + i] = a[i * n + j];
  return t;
}

Matrix random_symmetric(size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Matrix a(n * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) a[i * n + j] = a[j * n + i] = normal(rng);
  return a;
}

// Rows orthonormal, by Gram–Schmidt on random rows.
Matrix random_orthogonal(size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Matrix q(n * n);
  for (size_t i = 0; i < n; ++i) {
    double* row = q.data() + i * n;
    for (size_t j = 0; j < n; ++j) row[j] = normal(rng);
    for (int pass = 0; pass < 2; ++pass)  // twice, for orthogonality to rounding
      for (size_t k = 0; k < i; ++k) {
        double dot = 0.0;
        for (size_t j = 0; j < n; ++j) dot += row[j] * q[k * n + j];
        for (size_t j = 0; j < n; ++j) row[j] -= dot * q[k * n + j];
      }
    double norm = 0.0;
    for (size_t j = 0; j < n; ++j) norm += row[j] * row[j];
    for (size_t j = 0; j < n; ++j) row[j] /= std::sqrt(norm);
  }
  return q;
}

// rows × dims samples x = A·z + mean with z ~ N(0, I): correlated features.
std::vector<double> correlated_samples(size_t rows, size_t dims, double mean, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Matrix mix(dims * dims);
  for (double& v : mix) v = normal(rng);
  std::vector<double> z(dims), x(rows * dims);
  for (size_t r = 0; r < rows; ++r) {
    for (double& v : z) v = normal(rng);
    for (size_t i = 0; i < dims; ++i) {
      double sum = mean;
      for (size_t k = 0; k < dims; ++k) sum += mix[i * dims + k] * z[k];
      x[r * dims + i] = sum;
    }
  }
  return x;
}

FeatureStatistics gaussian(const std::vector<double>& mean, const Matrix& covariance) {
  FeatureStatistics s;
  s.count = 1000;
  s.dims = int64_t(mean.size());
  s.mean = mean;
  s.covariance = covariance;
  return s;
}

// Inverse by Gauss–Jordan elimination with partial pivoting.
Matrix inverse(Matrix a, size_t n) {
  Matrix inv(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) inv[i * n + i] = 1.0;
  for (size_t col = 0; col < n; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < n; ++r)
      if (std::fabs(a[r * n + col]) > std::fabs(a[pivot * n + col])) pivot = r;
    for (size_t j = 0; j < n; ++j) {
      std::swap(a[col * n + j], a[pivot * n + j]);
      std::swap(inv[col * n + j], inv[pivot * n + j]);
    }
    const double d = a[col * n + col];
    for (size_t j = 0; j < n; ++j) {
      a[col * n + j] /= d;
      inv[col * n + j] /= d;
    }
    for (size_t r = 0; r < n; ++r) {
      if (r == col) continue;
      const double f = a[r * n + col];
      for (size_t j = 0; j < n; ++j) {
        a[r * n + j] -= f * a[col * n + j];
        inv[r * n + j] -= f * inv[col * n + j];
      }
    }
  }
  return inv;
}

// tr √M of the non-symmetric product M = Σ_g·Σ_r by the Denman–Beavers
// iteration (Y → √M), a method independent of the eigen route under test.
double trace_sqrt_denman_beavers(const Matrix& m, size_t n) {
  Matrix y = m, z(n * n, 0.0);
  for (size_t i = 0; i < n; ++i) z[i * n + i] = 1.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Matrix yi = inverse(y, n), zi = inverse(z, n);
    double change = 0.0;
    for (size_t i = 0; i < n * n; ++i) {
      const double next = 0.5 * (y[i] + zi[i]);
      change = std::max(change, std::fabs(next - y[i]));
      y[i] = next;
      z[i] = 0.5 * (z[i] + yi[i]);
    }
    if (change < 1e-15) break;
  }
  double trace = 0.0;
  for (size_t i = 0; i < n; ++i) trace += y[i * n + i];
  return trace;
}

double trace(const Matrix& a, size_t n) {
  double t = 0.0;
  for (size_t i = 0; i < n; ++i) t += a[i * n + i];
  return t;
}

// ---- symmetric eigen decomposition -----------------------------------------

TEST(SymmetricEigen, ReconstructsRandomSymmetricMatrices) {
  std::mt19937_64 rng(3);
  for (size_t n : {1, 2, 3, 7, 20, 64}) {
    const Matrix a = random_symmetric(n, rng);
    const SymmetricEigen e = symmetric_eigen(a.data(), int64_t(n));
    ASSERT_EQ(e.values.size(), n);
    EXPECT_TRUE(std::is_sorted(e.values.begin(), e.values.end())) << n;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        double rebuilt = 0.0, gram = 0.0;  // (V·Λ·Vᵀ)_ij and (V·Vᵀ)_ij
        for (size_t k = 0; k < n; ++k) {
          rebuilt += e.vectors[k * n + i] * e.values[k] * e.vectors[k * n + j];
          gram += e.vectors[i * n + k] * e.vectors[j * n + k];
        }
        EXPECT_NEAR(rebuilt, a[i * n + j], 1e-9) << "n " << n << " at " << i << ", " << j;
        EXPECT_NEAR(gram, i == j ? 1.0 : 0.0, 1e-12) << "n " << n << " at " << i << ", " << j;
      }
  }
}

TEST(SymmetricEigen, FindsKnownAndRepeatedEigenvalues) {
  std::mt19937_64 rng(5);
  const std::vector<double> lambda = {5.0, -3.0, 2.0, 0.0, 2.0, 1e-9, 2.0};
  const size_t n = lambda.size();
  const Matrix q = random_orthogonal(n, rng);
  Matrix a(n * n, 0.0);  // Σ λ_k q_k q_kᵀ
  for (size_t k = 0; k < n; ++k)
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) a[i * n + j] += lambda[k] * q[k * n + i] * q[k * n + j];
  const SymmetricEigen e = symmetric_eigen(a.data(), int64_t(n));
  std::vector<double> expected = lambda;
  std::sort(expected.begin(), expected.end());
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(e.values[i], expected[i], 1e-13) << i;
    for (size_t r = 0; r < n; ++r) {  // A·v = λ·v
      double av = 0.0;
      for (size_t c = 0; c < n; ++c) av += a[r * n + c] * e.vectors[i * n + c];
      EXPECT_NEAR(av, e.values[i] * e.vectors[i * n + r], 1e-13) << i << ", " << r;
    }
  }
}

TEST(SymmetricEigen, RejectsBadMatrices) {
  const Matrix asymmetric = {1.0, 2.0, 2.1, 1.0};
  EXPECT_THROW(symmetric_eigen(asymmetric.data(), 2), Error);
  const Matrix nan = {1.0, NAN, NAN, 1.0};
  EXPECT_THROW(symmetric_eigen(nan.data(), 2), Error);
  EXPECT_THROW(symmetric_eigen(asymmetric.data(), 0), Error);
}

// ---- statistics and the distance -------------------------------------------

TEST(FeatureStatistics, MatchesTheTextbookFormulasInLongDouble) {
  std::mt19937_64 rng(11);
  const size_t rows = 150, dims = 5;  // two full 64-row blocks and a partial one
  const std::vector<double> x = correlated_samples(rows, dims, 1000.0, rng);
  const FeatureStatistics s = feature_statistics(x.data(), int64_t(rows), int64_t(dims));
  EXPECT_EQ(s.count, int64_t(rows));
  EXPECT_EQ(s.dims, int64_t(dims));
  // One pass of raw sums: (Σxᵢxⱼ − N·μᵢμⱼ)/(N − 1), exact enough in long double.
  for (size_t i = 0; i < dims; ++i) {
    long double si = 0;
    for (size_t r = 0; r < rows; ++r) si += x[r * dims + i];
    EXPECT_NEAR(s.mean[i], double(si / rows), 1e-12);
    for (size_t j = 0; j < dims; ++j) {
      long double sj = 0, sij = 0;
      for (size_t r = 0; r < rows; ++r) {
        sj += x[r * dims + j];
        sij += static_cast<long double>(x[r * dims + i]) * x[r * dims + j];
      }
      const double expected = double((sij - si * sj / rows) / (rows - 1));
      EXPECT_NEAR(s.covariance[i * dims + j], expected, 1e-7 * std::fabs(expected) + 1e-9) << i << ", " << j;
    }
  }
  // float input gives the same statistics as the same values in double.
  const std::vector<float> xf(x.begin(), x.end());
  const std::vector<double> xd(xf.begin(), xf.end());
  const FeatureStatistics sf = feature_statistics(xf.data(), int64_t(rows), int64_t(dims));
  const FeatureStatistics sd = feature_statistics(xd.data(), int64_t(rows), int64_t(dims));
  EXPECT_EQ(sf.mean, sd.mean);
  EXPECT_EQ(sf.covariance, sd.covariance);
}

TEST(FrechetDistance, IdenticalSetsGiveZeroAndAMeanShiftItsSquare) {
  std::mt19937_64 rng(13);
  for (size_t dims : {1, 8, 96}) {
    const size_t rows = 4 * dims + 20;
    const std::vector<double> x = correlated_samples(rows, dims, 0.5, rng);
    const FeatureStatistics s = feature_statistics(x.data(), int64_t(rows), int64_t(dims));
    const double scale = trace(s.covariance, dims);
    EXPECT_NEAR(frechet_distance(s, s), 0.0, 1e-11 * scale) << dims;

    std::vector<double> shifted = x, delta(dims);
    double squared = 0.0;
    for (size_t i = 0; i < dims; ++i) {
      delta[i] = 0.25 * double(i % 5) - 0.4;
      squared += delta[i] * delta[i];
    }
    for (size_t r = 0; r < rows; ++r)
      for (size_t i = 0; i < dims; ++i) shifted[r * dims + i] += delta[i];
    EXPECT_NEAR(frechet_distance(x.data(), int64_t(rows), shifted.data(), int64_t(rows), int64_t(dims)), squared,
                1e-10 * (scale + squared))
        << dims;
  }
}

TEST(FrechetDistance, DiagonalCovariancesHaveTheClosedForm) {
  // Per dimension (μ_g − μ_r)² + (√a − √b)²; a zero variance makes Σ singular.
  const std::vector<double> mean_g = {0.0, 1.0, -2.0, 3.0}, mean_r = {0.5, 1.0, 0.0, 3.0};
  const std::vector<double> var_g = {1.0, 4.0, 0.0, 2.5}, var_r = {9.0, 4.0, 4.0, 0.1};
  Matrix cov_g(16, 0.0), cov_r(16, 0.0);
  double expected = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    cov_g[i * 5] = var_g[i];
    cov_r[i * 5] = var_r[i];
    const double d = mean_g[i] - mean_r[i], s = std::sqrt(var_g[i]) - std::sqrt(var_r[i]);
    expected += d * d + s * s;
  }
  EXPECT_NEAR(frechet_distance(gaussian(mean_g, cov_g), gaussian(mean_r, cov_r)), expected, 1e-12);
}

TEST(FrechetDistance, RotatedGaussiansMatchTheTwoByTwoClosedForm) {
  // For 2 × 2 M with non-negative eigenvalues, (tr √M)² = tr M + 2·√det M.
  const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
  const Matrix rot = {c, -s, s, c}, diag = {4.0, 0.0, 0.0, 0.25};
  const Matrix cov_g = multiply(multiply(rot, diag, 2), transpose(rot, 2), 2);
  const Matrix cov_r = {2.0, 0.3, 0.3, 0.5};
  const Matrix m = multiply(cov_g, cov_r, 2);
  const double det = m[0] * m[3] - m[1] * m[2];
  const double trace_sqrt = std::sqrt(trace(m, 2) + 2.0 * std::sqrt(det));
  const std::vector<double> mean_g = {1.0, -1.0}, mean_r = {0.0, 0.5};
  const double expected = 1.0 + 2.25 + trace(cov_g, 2) + trace(cov_r, 2) - 2.0 * trace_sqrt;
  EXPECT_NEAR(frechet_distance(gaussian(mean_g, cov_g), gaussian(mean_r, cov_r)), expected, 1e-13);
}

TEST(FrechetDistance, MatchesADenmanBeaversSquareRootAndIsSymmetric) {
  std::mt19937_64 rng(17);
  const size_t dims = 6;
  const std::vector<double> g = correlated_samples(300, dims, 0.2, rng);
  const std::vector<double> r = correlated_samples(500, dims, -0.1, rng);
  const FeatureStatistics sg = feature_statistics(g.data(), 300, int64_t(dims));
  const FeatureStatistics sr = feature_statistics(r.data(), 500, int64_t(dims));
  double expected = trace(sg.covariance, dims) + trace(sr.covariance, dims) -
                    2.0 * trace_sqrt_denman_beavers(multiply(sg.covariance, sr.covariance, dims), dims);
  for (size_t i = 0; i < dims; ++i) expected += (sg.mean[i] - sr.mean[i]) * (sg.mean[i] - sr.mean[i]);
  const double forward = frechet_distance(sg, sr);
  EXPECT_NEAR(forward, expected, 1e-10 * expected);
  EXPECT_NEAR(frechet_distance(sr, sg), forward, 1e-11 * forward);
  EXPECT_GT(forward, 0.1);
}

TEST(FrechetDistance, FewerSamplesThanFeaturesStaysExact) {
  // Rank-4 covariances of 12 features: the square root meets zero eigenvalues.
  std::mt19937_64 rng(19);
  const size_t rows = 5, dims = 12;
  const std::vector<double> x = correlated_samples(rows, dims, 0.0, rng);
  std::vector<double> shifted = x;
  for (size_t r = 0; r < rows; ++r) shifted[r * dims + 3] += 2.0;
  const FeatureStatistics s = feature_statistics(x.data(), int64_t(rows), int64_t(dims));
  const double scale = trace(s.covariance, dims);
  EXPECT_NEAR(frechet_distance(x.data(), int64_t(rows), x.data(), int64_t(rows), int64_t(dims)), 0.0, 1e-7 * scale);
  EXPECT_NEAR(frechet_distance(x.data(), int64_t(rows), shifted.data(), int64_t(rows), int64_t(dims)), 4.0,
              1e-7 * scale);
}

TEST(FrechetDistance, RejectsBadInput) {
  const std::vector<float> x = {1, 2, 3, 4, 5, 6};
  EXPECT_THROW(feature_statistics(x.data(), 1, 6), Error);  // one sample has no covariance
  EXPECT_THROW(feature_statistics(x.data(), 2, 0), Error);
  std::vector<float> bad = x;
  bad[4] = std::numeric_limits<float>::infinity();
  try {
    feature_statistics(bad.data(), 2, 3);
    FAIL() << "non-finite feature accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("feature 1 of sample 1"), std::string::npos) << e.what();
  }
  const FeatureStatistics three = feature_statistics(x.data(), 2, 3);
  const FeatureStatistics two = feature_statistics(x.data(), 3, 2);
  EXPECT_THROW(frechet_distance(three, two), Error);  // mismatched F
  FeatureStatistics broken = three;
  broken.covariance.pop_back();
  EXPECT_THROW(frechet_distance(broken, three), Error);
  broken = three;
  broken.mean[0] = NAN;
  EXPECT_THROW(frechet_distance(three, broken), Error);
  broken = three;
  broken.count = 1;
  EXPECT_THROW(frechet_distance(three, broken), Error);
}

}  // namespace
}  // namespace c2g2::metrics
