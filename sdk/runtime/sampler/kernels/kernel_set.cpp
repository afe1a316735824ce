#include "sampler/kernels/kernel_set.h"

namespace c2g2::sampler::kernels {

const KernelSet* avx512_kernels() {
#if defined(C2G2_AVX512_KERNELS)
  // libgcc reports AVX-512 only when the OS also saves the zmm state.
  if (__builtin_cpu_supports("avx512f")) return &avx512_kernel_table();
#endif
  return nullptr;
}

const KernelSet& select_kernels(bool allow_avx512) {
  const KernelSet* fast = allow_avx512 ? avx512_kernels() : nullptr;
  return fast ? *fast : portable_kernels();
}

}  // namespace c2g2::sampler::kernels
