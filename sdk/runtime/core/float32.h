// Reading a JSON number (a double) into float32 without undefined behaviour.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

namespace c2g2 {

// `d` rounded to the nearest float32, or nothing when it is not finite or
// rounds to infinity. Spelled out because a C++ cast of an out-of-range value
// is undefined, and the shortest decimal of FLT_MAX lies just above it.
inline std::optional<float> to_float32(double d) {
  constexpr double kMax = std::numeric_limits<float>::max();
  constexpr double kRoundsToInfinity = kMax + 0x1p103;  // FLT_MAX plus half an ulp
  if (std::fabs(d) <= kMax) return static_cast<float>(d);
  if (std::fabs(d) < kRoundsToInfinity) return static_cast<float>(std::copysign(kMax, d));
  return std::nullopt;
}

}  // namespace c2g2
