// Unnormalised forward DFT of real float64 signals of one power-of-two length:
// X[k] = Σₙ x[n]·e^{−2πikn/N} for k = 0…N/2, the transform numpy's rfft
// computes inside librosa's STFT. Accurate to a few ulp of max|X|, far below
// the complex64 rounding librosa applies afterwards.
#pragma once

#include <complex>
#include <vector>

namespace c2g2::audio {

class RealFft {
 public:
  // Throws kInvalidArgument unless length is a power of two ≥ 2.
  explicit RealFft(int length);

  int length() const { return length_; }
  int bins() const { return length_ / 2 + 1; }
  // input: length() samples; output: bins() values.
  void forward(const double* input, std::complex<double>* output) const;

 private:
  int length_;
  std::vector<std::complex<double>> twiddles_;  // e^{−2πij/N}, j < N/2, each from cos/sin directly
  std::vector<int> bit_reverse_;                // permutation of the N/2-point transform
};

}  // namespace c2g2::audio
