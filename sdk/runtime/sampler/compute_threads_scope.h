// A run computes with its plan's thread count on the calling thread (libtorch
// keeps the count per thread under OpenMP) and gives the thread its own count
// back afterwards, so concurrent sessions and streams each keep theirs. The
// count is only set when it differs: setting it restarts OpenMP's team.
#pragma once

#include <ATen/Parallel.h>

namespace c2g2::sampler {

class ComputeThreadsScope {
 public:
  explicit ComputeThreadsScope(int threads) : previous_(at::get_num_threads()) {
    if (threads != previous_) at::set_num_threads(threads);
  }
  ~ComputeThreadsScope() {
    if (at::get_num_threads() != previous_) at::set_num_threads(previous_);
  }
  ComputeThreadsScope(const ComputeThreadsScope&) = delete;
  ComputeThreadsScope& operator=(const ComputeThreadsScope&) = delete;

 private:
  int previous_;
};

}  // namespace c2g2::sampler
