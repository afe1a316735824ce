// The process-wide compute thread count of the C ABI (c2g2_set_compute_threads),
// which sessions without a count of their own run with.
#pragma once

namespace c2g2::capi {

// 0 = all hardware cores (the initial value).
int process_compute_threads();

}  // namespace c2g2::capi
