#include "audio/real_fft.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace c2g2::audio {

RealFft::RealFft(int length) : length_(length) {
  if (length < 2 || (length & (length - 1)) != 0)
    fail(ErrorCode::kInvalidArgument, "RealFft: length " + std::to_string(length) + " is not a power of two >= 2");
  const int half = length / 2;
  // Each twiddle from its own angle: a recurrence would accumulate error.
  const double pi = std::acos(-1.0);
  twiddles_.resize(static_cast<size_t>(half));
  for (int j = 0; j < half; ++j) {
    const double angle = -2.0 * pi * j / length;
    twiddles_[static_cast<size_t>(j)] = {std::cos(angle), std::sin(angle)};
  }
  bit_reverse_.resize(static_cast<size_t>(half));
  int bits = 0;
  while ((1 << bits) < half) ++bits;
  for (int i = 0; i < half; ++i) {
    int r = 0;
    for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1) << (bits - 1 - b);
    bit_reverse_[static_cast<size_t>(i)] = r;
  }
}

void RealFft::forward(const double* input, std::complex<double>* output) const {
  const int half = length_ / 2;
  // The real signal packed as half as many complex samples, even samples in
  // the real part and odd ones in the imaginary part.
  std::vector<std::complex<double>> z(static_cast<size_t>(half));
  for (int m = 0; m < half; ++m) z[static_cast<size_t>(bit_reverse_[static_cast<size_t>(m)])] = {input[2 * m], input[2 * m + 1]};

  // Iterative radix-2 decimation in time; the size-`span` stage uses every
  // (N/span)-th twiddle of the N-point table.
  for (int span = 2; span <= half; span *= 2) {
    const int stride = length_ / span;
    for (int start = 0; start < half; start += span)
      for (int j = 0; j < span / 2; ++j) {
        std::complex<double>& a = z[static_cast<size_t>(start + j)];
        std::complex<double>& b = z[static_cast<size_t>(start + j + span / 2)];
        const std::complex<double> t = twiddles_[static_cast<size_t>(j * stride)] * b;
        b = a - t;
        a += t;
      }
  }

  // Split Z into the transforms of the even (E) and odd (O) samples:
  // E[k] = (Z[k] + conj Z[M−k]) / 2, O[k] = (Z[k] − conj Z[M−k]) / 2i, and
  // X[k] = E[k] + e^{−2πik/N}·O[k].
  output[0] = {z[0].real() + z[0].imag(), 0.0};
  output[half] = {z[0].real() - z[0].imag(), 0.0};
  for (int k = 1; k < half; ++k) {
    const std::complex<double> zk = z[static_cast<size_t>(k)];
    const std::complex<double> zc = std::conj(z[static_cast<size_t>(half - k)]);
    const std::complex<double> even = 0.5 * (zk + zc);
    const std::complex<double> diff = 0.5 * (zk - zc);
    const std::complex<double> odd = {diff.imag(), -diff.real()};  // diff / i
    output[k] = even + twiddles_[static_cast<size_t>(k)] * odd;
  }
}

}  // namespace c2g2::audio
