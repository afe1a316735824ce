#include "sampler/kernels/packed_linear.h"

#include "core/error.h"

namespace c2g2::sampler::kernels {

PackedLinear pack_linear(const float* weight, int64_t out, int64_t row_stride, int64_t k_begin, int64_t k_count,
                         const float* bias) {
  if (out % kPanel != 0)
    fail(ErrorCode::kModelIncompatible,
         "fast noise predictor: layer width " + std::to_string(out) + " is not a multiple of " +
             std::to_string(kPanel));
  PackedLinear p;
  p.in = k_count;
  p.out = out;
  p.panels = AlignedFloats(out * k_count);
  p.bias = AlignedFloats(out);
  for (int64_t n = 0; n < out; ++n) {
    float* column = p.panels.data() + (n / kPanel) * k_count * kPanel + n % kPanel;
    const float* row = weight + n * row_stride + k_begin;
    for (int64_t k = 0; k < k_count; ++k) column[k * kPanel] = row[k];
    if (bias) p.bias.data()[n] = bias[n];
  }
  return p;
}

}  // namespace c2g2::sampler::kernels
