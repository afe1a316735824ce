// Which instruction set the fused kernels may use: a run's own cap (session
// option, c2g2_run_options.isa, CLI --isa) and the process's $C2G2_ISA, so an
// AVX2 desktop can be measured on an AVX-512 machine. Both only lower what the
// CPU runs; the lowest of the three wins. Torch-free.
#pragma once

#include <optional>
#include <string>

#include "sampler/compute_device.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2 {

using sampler::kernels::Isa;

// "portable", "avx2", "avx512" (any case); "native" (or empty) = no cap.
// Throws kInvalidArgument naming `what` and the accepted words.
std::optional<Isa> parse_isa(const std::string& text, const std::string& what);
const char* isa_name(Isa isa);

// What runs the noise predictor: the fused kernels' ISA ("avx512", "avx2"),
// or "libtorch" (on a GPU, fused kernels off, or no vector set under the cap:
// the portable kernels are slower than the modules).
const char* planned_kernels(ComputeDevice device, bool fast_kernels, Isa isa);

// The ISA the fused kernels use under `requested` (empty = no cap of the
// run's own), $C2G2_ISA and the CPU; a bad $C2G2_ISA is refused naming it.
// The first call also caps oneDNN for the process at $C2G2_ISA.
Isa effective_isa(std::optional<Isa> requested);

}  // namespace c2g2
