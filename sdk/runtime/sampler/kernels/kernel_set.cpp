#include "sampler/kernels/kernel_set.h"

namespace c2g2::sampler::kernels {

const KernelSet* avx2_kernels() {
#if defined(C2G2_AVX2_KERNELS)
  // The file is compiled for both (-mavx2 -mfma); libgcc reports AVX2 only
  // when the OS also saves the ymm state.
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return &avx2_kernel_table();
#endif
  return nullptr;
}

const KernelSet* avx512_kernels() {
#if defined(C2G2_AVX512_KERNELS)
  // libgcc reports AVX-512 only when the OS also saves the zmm state.
  if (__builtin_cpu_supports("avx512f")) return &avx512_kernel_table();
#endif
  return nullptr;
}

Isa best_isa() { return select_kernels(Isa::kAvx512).isa; }

const KernelSet& select_kernels(Isa cap) {
  if (cap >= Isa::kAvx512)
    if (const KernelSet* set = avx512_kernels()) return *set;
  if (cap >= Isa::kAvx2)
    if (const KernelSet* set = avx2_kernels()) return *set;
  return portable_kernels();
}

}  // namespace c2g2::sampler::kernels
