#include "sampler/precision_setting.h"

#include <cstdlib>

#include "core/ascii_lower.h"
#include "core/error.h"
#include "sampler/kernels/onednn_gemm.h"

namespace c2g2 {

std::optional<Precision> parse_precision(const std::string& text, const std::string& what) {
  const std::string word = ascii_lower(text);
  if (word.empty() || word == "default") return std::nullopt;
  if (word == "fp32") return Precision::kFp32;
  if (word == "bf16") return Precision::kBf16;
  fail(ErrorCode::kInvalidArgument, what + " is '" + text + "': expected fp32, bf16 or default");
}

const char* precision_name(Precision precision) { return precision == Precision::kBf16 ? "bf16" : "fp32"; }

Precision effective_precision(std::optional<Precision> requested, bool kernels_run, sampler::kernels::Isa isa) {
  std::optional<Precision> environment;
  if (const char* text = std::getenv("C2G2_PRECISION"))
    environment = parse_precision(text, "the environment variable C2G2_PRECISION");
  const Precision wanted = requested.value_or(environment.value_or(Precision::kFp32));
  if (wanted == Precision::kBf16 && kernels_run && sampler::kernels::onednn_runs(isa, Precision::kBf16))
    return Precision::kBf16;
  return Precision::kFp32;
}

}  // namespace c2g2
