// AVX2 + FMA kernels (compiled with -mavx2 -mfma; reached only after the CPU
// check in kernel_set.cpp), for the CPUs without AVX-512: simd_kernels.h over
// 8-wide registers, the GEMM tile 3 rows × 32 columns in 12 ymm accumulators.
#include "sampler/kernels/avx2_math.h"
#include "sampler/kernels/simd_kernels.h"

namespace c2g2::sampler::kernels {

const KernelSet& avx2_kernel_table() { return simd::kernel_table<avx2::Simd>("avx2", Isa::kAvx2); }

}  // namespace c2g2::sampler::kernels
