// The p-th percentile of a set of values, header-only so that torch-free
// code (the viewer) shares it with the runtime.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace c2g2 {

// The p-th percentile (0 .. 100) by linear interpolation between ranks; 0 when empty.
inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * double(values.size() - 1);
  const size_t below = size_t(rank);
  const size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (values[above] - values[below]) * (rank - double(below));
}

}  // namespace c2g2
