// c2g2_kernel_isa, c2g2_kernel_precision, and the C2G2_ISA_* caps and
// C2G2_PRECISION_* choices of the options and setters.
#include "capi/capi_isa.h"

#include <string>

#include "c2g2/c2g2.h"
#include "capi/capi_guard.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace c2g2::capi {

std::optional<Isa> isa_from(int32_t isa, const char* argument) {
  require_range(isa, C2G2_ISA_NATIVE, C2G2_ISA_AVX512,
                (std::string(argument) + " (C2G2_ISA_NATIVE, _AVX512, _AVX2 or _PORTABLE)").c_str());
  switch (isa) {
    case C2G2_ISA_PORTABLE: return Isa::kPortable;
    case C2G2_ISA_AVX2: return Isa::kAvx2;
    case C2G2_ISA_AVX512: return Isa::kAvx512;
    default: return std::nullopt;
  }
}

std::optional<Precision> precision_from(int32_t precision, const char* argument) {
  require_range(precision, C2G2_PRECISION_DEFAULT, C2G2_PRECISION_BF16,
                (std::string(argument) + " (C2G2_PRECISION_DEFAULT, _FP32 or _BF16)").c_str());
  switch (precision) {
    case C2G2_PRECISION_FP32: return Precision::kFp32;
    case C2G2_PRECISION_BF16: return Precision::kBf16;
    default: return std::nullopt;
  }
}

ComputeDevice device_from(int32_t device, const char* argument) {
  require_range(device, C2G2_DEVICE_CPU, C2G2_DEVICE_CUDA, argument);
  return device == C2G2_DEVICE_CUDA ? ComputeDevice::kCuda : ComputeDevice::kCpu;
}

}  // namespace c2g2::capi

C2G2_API c2g2_status c2g2_kernel_isa(int32_t isa, int32_t* out_isa) {
  return guarded("c2g2_kernel_isa", [&] {
    require(out_isa, "out_isa");
    const Isa used = effective_isa(isa_from(isa, "isa"));
    *out_isa = used == Isa::kAvx512 ? C2G2_ISA_AVX512 : used == Isa::kAvx2 ? C2G2_ISA_AVX2 : C2G2_ISA_PORTABLE;
  });
}

C2G2_API c2g2_status c2g2_kernel_precision(int32_t precision, int32_t* out_precision) {
  return guarded("c2g2_kernel_precision", [&] {
    require(out_precision, "out_precision");
    const Precision used =
        effective_precision(precision_from(precision, "precision"), true, effective_isa(std::nullopt));
    *out_precision = used == Precision::kBf16 ? C2G2_PRECISION_BF16 : C2G2_PRECISION_FP32;
  });
}
