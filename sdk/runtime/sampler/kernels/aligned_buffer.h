// A zero-initialised float array on a 64-byte boundary, so that every row the
// kernels touch starts on a cache line and vector loads never split one.
// Large arrays are placed for transparent huge pages where the OS offers them:
// faulting in 25 MB of packed weights page by page costs ~100 ms in a VM.
#pragma once

#include <cstdint>
#include <memory>

namespace c2g2::sampler::kernels {

class AlignedFloats {
 public:
  AlignedFloats() = default;
  explicit AlignedFloats(int64_t count);

  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }
  int64_t size() const { return size_; }

 private:
  struct Free {
    void operator()(float* p) const;
  };
  std::unique_ptr<float[], Free> data_;
  int64_t size_ = 0;
};

}  // namespace c2g2::sampler::kernels
