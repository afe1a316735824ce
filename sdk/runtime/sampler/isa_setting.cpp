#include "sampler/isa_setting.h"

#include <algorithm>
#include <cstdlib>

#include "core/ascii_lower.h"
#include "core/error.h"
#include "sampler/kernels/onednn_gemm.h"

namespace c2g2 {

std::optional<Isa> parse_isa(const std::string& text, const std::string& what) {
  const std::string word = ascii_lower(text);
  if (word.empty() || word == "native") return std::nullopt;
  if (word == "portable") return Isa::kPortable;
  if (word == "avx2") return Isa::kAvx2;
  if (word == "avx512") return Isa::kAvx512;
  fail(ErrorCode::kInvalidArgument, what + " is '" + text + "': expected native, avx512, avx2 or portable");
}

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::kPortable: return "portable";
    case Isa::kAvx2: return "avx2";
    case Isa::kAvx512: return "avx512";
  }
  return "?";
}

const char* planned_kernels(ComputeDevice device, bool fast_kernels, Isa isa) {
  return device == ComputeDevice::kCpu && fast_kernels && isa != Isa::kPortable ? isa_name(isa) : "libtorch";
}

Isa effective_isa(std::optional<Isa> requested) {
  Isa isa = sampler::kernels::best_isa();
  if (requested) isa = std::min(isa, *requested);
  const char* environment = std::getenv("C2G2_ISA");
  const std::optional<Isa> cap =
      environment ? parse_isa(environment, "the environment variable C2G2_ISA") : std::nullopt;
  if (cap) isa = std::min(isa, *cap);
  // oneDNN's cap is the process's: the first plan sets it, before its first primitive.
  sampler::kernels::cap_onednn_isa(cap);
  return isa;
}

}  // namespace c2g2
