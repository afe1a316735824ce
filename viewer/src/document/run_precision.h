// A Precision as the C ABI takes it (c2g2_run_options.precision,
// c2g2_stream_options.precision), and what a request computes in on this
// machine (c2g2_kernel_precision), so the UI can say where bf16 runs in fp32.
#pragma once

#include <cstdint>

#include "document/document.h"

namespace c2g2::viewer {

// C2G2_PRECISION_DEFAULT, _FP32 or _BF16.
int32_t precision_option(Precision precision);

// kFp32 or kBf16: what a run asking for `requested` computes in here, the
// CPU, the build and $C2G2_PRECISION applied. Throws std::runtime_error with
// the SDK's message for a bad $C2G2_PRECISION (every run refuses it too).
Precision kernel_precision(Precision requested);

}  // namespace c2g2::viewer
