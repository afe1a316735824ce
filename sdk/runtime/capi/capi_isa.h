// C2G2_ISA_* caps and C2G2_PRECISION_* choices as the runtime's, checked where they enter.
#pragma once

#include <cstdint>
#include <optional>

#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"

namespace c2g2::capi {

// kInvalidArgument naming `argument` for a value that is no C2G2_ISA_*.
std::optional<Isa> isa_from(int32_t isa, const char* argument);
// kInvalidArgument naming `argument` for a value that is no C2G2_PRECISION_*.
std::optional<Precision> precision_from(int32_t precision, const char* argument);
// A C2G2_DEVICE_* value; out of range: kInvalidArgument naming `argument`.
ComputeDevice device_from(int32_t device, const char* argument);

}  // namespace c2g2::capi
