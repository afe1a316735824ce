// AVX-512 kernels (compiled with -mavx512f; reached only after the CPU check
// in kernel_set.cpp): simd_kernels.h over 16-wide registers. The GEMM keeps a
// 12-row × 32-column tile of y in 24 zmm accumulators: on one Zen 5 core it
// runs the predictor's shapes (34–68 rows) at 170–210 GFLOP/s, where OpenBLAS
// 0.3.21 (its AVX2 kernels on that CPU) gives 70–93.
#include "sampler/kernels/avx512_math.h"
#include "sampler/kernels/simd_kernels.h"

namespace c2g2::sampler::kernels {

const KernelSet& avx512_kernel_table() { return simd::kernel_table<avx512::Simd>("avx512", Isa::kAvx512); }

}  // namespace c2g2::sampler::kernels
