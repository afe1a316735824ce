// splitmix64 of (seed, counter): independent, reproducible seeds for the
// parts of a job (a sampling window, a training step) from one user seed.
#pragma once

#include <cstdint>

namespace c2g2 {

inline uint64_t mix_seed(uint64_t seed, uint64_t counter) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (counter + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace c2g2
