// The noise predictor's GEMMs through oneDNN's matmul (Debian's libdnnl, the
// library libtorch itself loads): a Linear's weights reordered once into
// oneDNN's layout in the compute precision, one primitive per call site,
// float32 output. oneDNN runs single-threaded inside the predictor's own
// thread team. Torch-free; in a build without oneDNN nothing here runs
// (onednn_runs is false) and the hand kernels serve every run.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/packed_linear.h"

namespace c2g2::sampler::kernels {

// Caps the instruction set oneDNN uses in this process at `cap` (empty: no
// cap), once: only the first call counts, and only if no oneDNN primitive
// (libtorch's included) was created before it.
void cap_onednn_isa(std::optional<Isa> cap);

// Whether oneDNN runs the GEMMs of a run whose kernels are capped at `isa`
// in `precision`: the build has oneDNN, the ISA oneDNN uses in this process
// is within `isa` (a run capped below it keeps the hand kernels) and, for
// bf16, has bf16 instructions (AVX-512 bf16 or AMX).
bool onednn_runs(Isa isa, Precision precision);

// The instruction set oneDNN uses in this process (e.g. "avx512_core_bf16"),
// for labels and reports; empty without oneDNN.
const char* onednn_isa_name();

// Output columns [panel_begin, panel_end) (kPanel units) of a Linear in
// oneDNN's blocked layout for a GEMM of `rows` rows.
class OnednnWeights {
 public:
  OnednnWeights(const PackedLinear& w, int64_t panel_begin, int64_t panel_end, int64_t rows, Precision precision);
  ~OnednnWeights();
  OnednnWeights(const OnednnWeights&) = delete;
  OnednnWeights& operator=(const OnednnWeights&) = delete;

  struct State;
  const State& state() const { return *state_; }

 private:
  std::unique_ptr<State> state_;
};

// One call site: c (rows × the slice's columns, stride ldc) gets
// a (rows × K, stride lda)·Wᵀ + bias through `epilogue`.
class OnednnGemm {
 public:
  OnednnGemm(const OnednnWeights& w, int64_t rows, int64_t lda, int64_t ldc, Epilogue epilogue);
  ~OnednnGemm();
  OnednnGemm(OnednnGemm&&) noexcept;
  OnednnGemm& operator=(OnednnGemm&&) noexcept;

  // Whether this site was made for these arguments.
  bool fits(const PackedLinear& w, int64_t panel_begin, int64_t panel_end, int64_t rows, int64_t lda, int64_t ldc,
            Epilogue epilogue) const;
  void run(const float* a, float* c);
  // The kernel oneDNN picked for this site (e.g. "brg:avx512_core_bf16";
  // "ref:any" is its slow reference code), for tests and diagnostics.
  const char* implementation() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace c2g2::sampler::kernels
