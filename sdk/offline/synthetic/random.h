// The synthetic corpus's only source of randomness: SplitMix64, written out
// here instead of <random>'s distributions, whose output differs between
// standard libraries. Same seed → same corpus on every platform.
#pragma once

#include <cstddef>
#include <cstdint>

namespace c2g2 {

class SyntheticRng {
 public:
  explicit SyntheticRng(uint64_t seed) : state_(seed) {}

  uint64_t next_u64() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // [0, n); n > 0. The modulo bias is below 2^-40 for the small n used here.
  size_t index(size_t n) { return static_cast<size_t>(next_u64() % n); }
  bool chance(double p) { return unit() < p; }

  // An independent stream for a sub-task, so adding draws to one part of
  // the generator does not shift every other part.
  SyntheticRng fork(uint64_t salt) { return SyntheticRng(next_u64() ^ (salt * 0xD1B54A32D192ED03ull)); }

 private:
  uint64_t state_;
};

}  // namespace c2g2
