// A Linear layer's weight stored for the GEMM kernels: Wᵀ cut into panels of
// kPanel output columns, each panel K×kPanel and contiguous, so the kernels
// stream every weight exactly once per row tile, in address order.
#pragma once

#include <cstdint>

#include "sampler/kernels/aligned_buffer.h"

namespace c2g2::sampler::kernels {

inline constexpr int64_t kPanel = 32;

struct PackedLinear {
  int64_t in = 0;   // K
  int64_t out = 0;  // N, a multiple of kPanel
  AlignedFloats panels;  // (out / kPanel) × in × kPanel
  AlignedFloats bias;    // out

  int64_t panel_count() const { return out / kPanel; }
  const float* panel(int64_t p) const { return panels.data() + p * in * kPanel; }
};

// Packs input columns [k_begin, k_begin + k_count) of a row-major torch-layout
// weight (out × row_stride, i.e. y = W·x) and its bias (nullptr: zeros).
PackedLinear pack_linear(const float* weight, int64_t out, int64_t row_stride, int64_t k_begin, int64_t k_count,
                         const float* bias);

}  // namespace c2g2::sampler::kernels
