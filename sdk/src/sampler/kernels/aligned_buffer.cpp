#include "sampler/kernels/aligned_buffer.h"

#include <cstdlib>
#include <cstring>
#include <new>

namespace c2g2::sampler::kernels {

namespace {
constexpr size_t kAlignment = 64;
}

AlignedFloats::AlignedFloats(int64_t count) : size_(count) {
  if (count <= 0) return;
  // aligned_alloc wants a size that is a multiple of the alignment.
  const size_t bytes = (static_cast<size_t>(count) * sizeof(float) + kAlignment - 1) / kAlignment * kAlignment;
  void* p = std::aligned_alloc(kAlignment, bytes);
  if (!p) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  data_.reset(static_cast<float*>(p));
}

void AlignedFloats::Free::operator()(float* p) const { std::free(p); }

}  // namespace c2g2::sampler::kernels
