#include "document/run_precision.h"

namespace c2g2::viewer {

int32_t precision_option(Precision precision) {
  switch (precision) {
    case Precision::kDefault: return C2G2_PRECISION_DEFAULT;
    case Precision::kFp32: return C2G2_PRECISION_FP32;
    case Precision::kBf16: return C2G2_PRECISION_BF16;
  }
  return C2G2_PRECISION_DEFAULT;
}

Precision kernel_precision(Precision requested) {
  int32_t used = C2G2_PRECISION_FP32;
  check(c2g2_kernel_precision(precision_option(requested), &used), "finding what the precision setting computes in");
  return used == C2G2_PRECISION_BF16 ? Precision::kBf16 : Precision::kFp32;
}

}  // namespace c2g2::viewer
