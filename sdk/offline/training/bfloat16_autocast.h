// Runs a scope under libtorch's CPU autocast to bfloat16: matrix products and
// convolutions take bfloat16 inputs (AMX / AVX-512 on this project's CPUs),
// while the parameters, their gradients and the ops autocast keeps in float32
// stay float32. Leaving the scope clears autocast's cache of cast weights, which
// would otherwise feed the next step weights from before the optimiser moved
// them.
#pragma once

#include <ATen/autocast_mode.h>

namespace c2g2 {

class Bfloat16Autocast {
 public:
  explicit Bfloat16Autocast(bool enabled) : enabled_(enabled) {
    if (!enabled_) return;
    was_enabled_ = at::autocast::is_cpu_enabled();
    was_dtype_ = at::autocast::get_autocast_cpu_dtype();
    at::autocast::set_cpu_enabled(true);
    at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
    at::autocast::increment_nesting();
  }
  ~Bfloat16Autocast() {
    if (!enabled_) return;
    if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    at::autocast::set_cpu_enabled(was_enabled_);
    at::autocast::set_autocast_cpu_dtype(was_dtype_);
  }
  Bfloat16Autocast(const Bfloat16Autocast&) = delete;
  Bfloat16Autocast& operator=(const Bfloat16Autocast&) = delete;

 private:
  bool enabled_;
  bool was_enabled_ = false;
  at::ScalarType was_dtype_ = at::kBFloat16;
};

}  // namespace c2g2
