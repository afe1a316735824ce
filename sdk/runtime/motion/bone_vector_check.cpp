#include "motion/bone_vector_check.h"

#include <cmath>

#include "core/number_text.h"

namespace c2g2 {

std::optional<std::string> bone_vector_problem(const float* values, size_t count, size_t bones,
                                               const BoneVectorBounds& bounds) {
  for (size_t at = 0; at + 2 < count; at += 3) {
    const size_t vector = at / 3;
    const std::string name = "bone " + std::to_string(vector % bones) +
                             (count > bones * 3 ? " of frame " + std::to_string(vector / bones) : std::string());
    const float* v = values + at;
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return name + " is " + (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) ? "NaN" : "infinite");
    // In double: the squares of large floats overflow float32.
    const double length = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    if (length < bounds.min_length)
      return name + " is zero length or nearly (" + short_number(length) + " long, less than " + short_number(bounds.min_length) +
             ": it has no direction)";
    if (length > bounds.max_length)
      return name + " is " + short_number(length) + " long, more than the limit of " + short_number(bounds.max_length);
  }
  return std::nullopt;
}

}  // namespace c2g2
