// What the fused noise predictor's GEMMs compute in: a run's own choice
// (session option, c2g2_run_options.precision, CLI --precision) or else the
// process's $C2G2_PRECISION, float32 by default. bf16 runs only where oneDNN
// runs it (the CPU has AVX-512 bf16 or AMX, within the run's ISA cap);
// elsewhere the run falls back to float32 and its provenance says so.
// Torch-free.
#pragma once

#include <optional>
#include <string>

#include "sampler/kernels/kernel_set.h"

namespace c2g2 {

using sampler::kernels::Precision;

// "fp32", "bf16" (any case); "default" (or empty) = no choice of its own.
// Throws kInvalidArgument naming `what` and the accepted words.
std::optional<Precision> parse_precision(const std::string& text, const std::string& what);
const char* precision_name(Precision precision);

// The precision a run computes in: `requested`, else $C2G2_PRECISION, else
// fp32; bf16 only where the fused kernels run (`kernels_run`) and oneDNN runs
// bf16 under `isa`. A bad $C2G2_PRECISION is refused naming it, whatever was requested.
Precision effective_precision(std::optional<Precision> requested, bool kernels_run, sampler::kernels::Isa isa);

}  // namespace c2g2
