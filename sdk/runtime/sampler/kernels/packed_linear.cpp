#include "sampler/kernels/packed_linear.h"

#include <string>

#include "core/error.h"

namespace c2g2::sampler::kernels {

int64_t packed_floats(int64_t out, int64_t in) { return out * in + out; }

PackedLinear pack_linear(const float* weight, int64_t out, int64_t row_stride, int64_t k_begin, int64_t k_count,
                         const float* bias, float* storage) {
  if (out % kPanel != 0)
    fail(ErrorCode::kModelIncompatible,
         "fast noise predictor: layer width " + std::to_string(out) + " is not a multiple of " +
             std::to_string(kPanel));
  float* panels = storage;
  float* packed_bias = storage + out * k_count;
  for (int64_t n = 0; n < out; ++n) {
    float* column = panels + (n / kPanel) * k_count * kPanel + n % kPanel;
    const float* row = weight + n * row_stride + k_begin;
    for (int64_t k = 0; k < k_count; ++k) column[k * kPanel] = row[k];
    if (bias) packed_bias[n] = bias[n];
  }
  return PackedLinear{k_count, out, panels, packed_bias};
}

}  // namespace c2g2::sampler::kernels
