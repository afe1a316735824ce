// The numeric kernels of the fast noise predictor behind one table, filled by
// an AVX-512 or an AVX2 + FMA implementation where the CPU has it and by
// portable C++ otherwise. All compute in float32 and agree with libtorch to
// rounding.
#pragma once

#include <cstdint>

#include "sampler/kernels/packed_linear.h"

namespace c2g2::sampler::kernels {

// What the GEMM does with y = a·Wᵀ + bias before it lands in c.
enum class Epilogue {
  kStore,       // c = y
  kAccumulate,  // c = c + y (the residual connections)
  kGelu,        // c = y·Φ(y), the exact (erf) GELU
};

// Largest frame count and head width the attention kernel accepts.
inline constexpr int64_t kMaxFrames = 64;
inline constexpr int64_t kMaxHeadDim = 64;

// The instruction sets a kernel set is written for, slowest first: a cap at
// one allows it and every set below it.
enum class Isa { kPortable, kAvx2, kAvx512 };

// What the noise predictor's GEMMs compute in. bf16: weights and GEMM inputs
// rounded to bfloat16, float32 accumulation and output (oneDNN, where the CPU
// has AVX-512 bf16 or AMX); everything else stays float32.
enum class Precision { kFp32, kBf16 };

struct KernelSet {
  const char* name;
  Isa isa;

  // Rows [0, rows) of a (stride lda) times panels [panel_begin, panel_end) of
  // w, written to the matching columns of c (stride ldc).
  void (*gemm)(const float* a, int64_t lda, int64_t rows, const PackedLinear& w, int64_t panel_begin,
               int64_t panel_end, float* c, int64_t ldc, Epilogue epilogue);

  // y = (x − mean)/√(var + eps)·gamma + beta per row of `width` (a multiple of
  // 16) contiguous values; y may be x.
  void (*layer_norm)(const float* x, int64_t rows, int64_t width, const float* gamma, const float* beta, float eps,
                     float* y);

  // One head of softmax(q·kᵀ·scale)·v over `frames` ≤ kMaxFrames rows; q, k, v
  // rows (head_dim ≤ kMaxHeadDim, a multiple of 16, values) at stride ld_qkv,
  // out rows at stride ld_out.
  void (*attention)(const float* q, const float* k, const float* v, int64_t ld_qkv, int64_t frames, int64_t head_dim,
                    float scale, float* out, int64_t ld_out);
};

const KernelSet& portable_kernels();
// nullptr where this build or this CPU lacks AVX2 and FMA.
const KernelSet* avx2_kernels();
// nullptr where this build or this CPU lacks AVX-512.
const KernelSet* avx512_kernels();
// The tables in avx2_kernels.cpp and avx512_kernels.cpp, built only with
// C2G2_AVX2_KERNELS and C2G2_AVX512_KERNELS; reach them through the functions
// above, which check the CPU first.
const KernelSet& avx2_kernel_table();
const KernelSet& avx512_kernel_table();

// The fastest instruction set whose kernels this build and this CPU run.
Isa best_isa();

// The fastest set at or below `cap` that this build and this CPU run (a lower
// cap: tests, diagnostics, comparisons).
const KernelSet& select_kernels(Isa cap);

}  // namespace c2g2::sampler::kernels
