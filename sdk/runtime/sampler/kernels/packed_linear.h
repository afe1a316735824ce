// A Linear layer's weight stored for the GEMM kernels: Wᵀ cut into panels of
// kPanel output columns, each panel K×kPanel and contiguous, so the kernels
// stream every weight exactly once per row tile, in address order. The floats
// live in storage owned by the caller (one block for a whole network).
#pragma once

#include <cstdint>

namespace c2g2::sampler::kernels {

inline constexpr int64_t kPanel = 32;

struct PackedLinear {
  int64_t in = 0;   // K
  int64_t out = 0;  // N, a multiple of kPanel
  const float* panels = nullptr;  // (out / kPanel) × in × kPanel
  const float* bias = nullptr;    // out

  int64_t panel_count() const { return out / kPanel; }
  const float* panel(int64_t p) const { return panels + p * in * kPanel; }
};

// Floats pack_linear() writes for an out × in layer (a multiple of kPanel, so
// consecutive layers in one block stay 128-byte aligned).
int64_t packed_floats(int64_t out, int64_t in);

// Packs input columns [k_begin, k_begin + k_count) of a row-major torch-layout
// weight (out × row_stride, i.e. y = W·x) and its bias (nullptr: zeros) into
// `storage` (packed_floats(out, k_count), 64-byte aligned, zero-initialised).
PackedLinear pack_linear(const float* weight, int64_t out, int64_t row_stride, int64_t k_begin, int64_t k_count,
                         const float* bias, float* storage);

}  // namespace c2g2::sampler::kernels
