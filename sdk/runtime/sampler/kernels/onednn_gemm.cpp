#include "sampler/kernels/onednn_gemm.h"

#include <string>

#include "core/error.h"

#if defined(C2G2_ONEDNN)
#include <oneapi/dnnl/dnnl.hpp>

#include <algorithm>
#include <mutex>
#include <unordered_map>
#include <vector>
#if DNNL_CPU_THREADING_RUNTIME == DNNL_RUNTIME_OMP
#include <omp.h>
#endif
#endif

namespace c2g2::sampler::kernels {

#if defined(C2G2_ONEDNN)
namespace {

using dt = dnnl::memory::data_type;
using tag = dnnl::memory::format_tag;
using dims = dnnl::memory::dims;

// oneDNN's OpenMP build would start an OpenMP team on every thread of the
// predictor's team that calls it (and size its blocking for it when a
// primitive is made): it runs single-threaded here, and the caller's own
// OpenMP setting (libtorch's threads) is given back afterwards.
class SingleThreaded {
 public:
#if DNNL_CPU_THREADING_RUNTIME == DNNL_RUNTIME_OMP
  SingleThreaded() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThreaded() { omp_set_num_threads(saved_); }

 private:
  int saved_;
#endif
};

dnnl::engine& engine() {
  static dnnl::engine e(dnnl::engine::kind::cpu, 0);
  return e;
}

unsigned effective_isa_bits() { return static_cast<unsigned>(dnnl::get_effective_cpu_isa()); }

// The ISA bits each cap of ours leaves to oneDNN (dnnl_cpu_isa_t masks).
unsigned allowed_bits(Isa isa) {
  switch (isa) {
    case Isa::kPortable: return dnnl_cpu_isa_sse41;
    case Isa::kAvx2: return dnnl_cpu_isa_avx2;
    case Isa::kAvx512: return ~0u;  // a run's AVX-512 cap leaves oneDNN all it has (AMX included)
  }
  return 0;
}

dnnl::memory::desc strided(int64_t rows, int64_t cols, int64_t stride, dt type) {
  return dnnl::memory::desc(dims{rows, cols}, type, dims{stride, 1});
}

dt compute_type(Precision p) { return p == Precision::kBf16 ? dt::bf16 : dt::f32; }

dnnl::primitive_attr attributes(Epilogue epilogue) {
  dnnl::post_ops ops;
  if (epilogue == Epilogue::kAccumulate) ops.append_sum(1.0f);
  if (epilogue == Epilogue::kGelu) ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_gelu_erf, 0.0f, 0.0f);
  dnnl::primitive_attr attr;
  attr.set_post_ops(ops);
  attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);  // each site its own: sites run on several threads at once
  return attr;
}

dnnl::matmul::primitive_desc matmul_desc(const dnnl::memory::desc& src, const dnnl::memory::desc& weights,
                                         int64_t n, const dnnl::memory::desc& dst, Epilogue epilogue) {
  const dnnl::memory::desc bias(dims{1, n}, dt::f32, tag::ab);
  return dnnl::matmul::primitive_desc(dnnl::matmul::desc(src, weights, bias, dst), attributes(epilogue), engine());
}

// oneDNN reports failures as exceptions of its own; the SDK's callers expect ours.
template <class F>
auto checked(const char* what, F&& f) {
  try {
    return f();
  } catch (const dnnl::error& e) {
    fail(ErrorCode::kInternal, std::string("oneDNN ") + what + ": " + e.what());
  }
}

}  // namespace

struct OnednnWeights::State {
  const PackedLinear* source;
  int64_t panel_begin, panel_end, k, n;
  Precision precision;
  dnnl::memory packed, bias;
};

OnednnWeights::OnednnWeights(const PackedLinear& w, int64_t panel_begin, int64_t panel_end, int64_t rows,
                             Precision precision)
    : state_(new State{&w, panel_begin, panel_end, w.in, (panel_end - panel_begin) * kPanel, precision, {}, {}}) {
  State& s = *state_;
  checked("weights", [&] {
    SingleThreaded one;
    const dt type = compute_type(precision);
    const dnnl::matmul::primitive_desc pd =
        matmul_desc(strided(rows, s.k, s.k, type), dnnl::memory::desc(dims{s.k, s.n}, type, tag::any), s.n,
                    strided(rows, s.n, s.n, dt::f32), Epilogue::kStore);
    // The slice as a plain K × n matrix, then in oneDNN's layout and precision.
    std::vector<float> plain(static_cast<size_t>(s.k * s.n));
    for (int64_t p = panel_begin; p < panel_end; ++p)
      for (int64_t k = 0; k < s.k; ++k)
        for (int64_t j = 0; j < kPanel; ++j) plain[k * s.n + (p - panel_begin) * kPanel + j] = w.panel(p)[k * kPanel + j];
    dnnl::memory user(dnnl::memory::desc(dims{s.k, s.n}, dt::f32, tag::ab), engine(), plain.data());
    s.packed = dnnl::memory(pd.weights_desc(), engine());
    dnnl::stream stream(engine());
    dnnl::reorder(user, s.packed).execute(stream, user, s.packed);
    stream.wait();
    s.bias = dnnl::memory(dnnl::memory::desc(dims{1, s.n}, dt::f32, tag::ab), engine(),
                          const_cast<float*>(w.bias + panel_begin * kPanel));
    return 0;
  });
}

OnednnWeights::~OnednnWeights() = default;

struct OnednnGemm::State {
  const OnednnWeights* weights;
  int64_t rows, lda, ldc;
  Epilogue epilogue;
  dnnl::stream stream;
  dnnl::matmul matmul;
  dnnl::memory a, c;
  dnnl::memory a_compute;   // a in bf16 (bf16 runs only)
  dnnl::reorder to_compute;  // a → a_compute
  // A slice of a layer's columns (ldc wider than the slice) goes through a
  // dense rows × n block (empty otherwise): oneDNN 2.6 runs a strided output
  // only with its reference kernel, hundreds of times slower. y is then
  // copied into c, or added to it for kAccumulate (the primitive itself only
  // stores).
  std::vector<float> dense;
  dnnl::memory scratchpad;
  std::unordered_map<int, dnnl::memory> args;
  std::string implementation;
};

OnednnGemm::OnednnGemm(const OnednnWeights& w, int64_t rows, int64_t lda, int64_t ldc, Epilogue epilogue)
    : state_(new State{&w, rows, lda, ldc, epilogue, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}}) {
  State& s = *state_;
  const OnednnWeights::State& ws = w.state();
  checked("matmul", [&] {
    SingleThreaded one;
    s.stream = dnnl::stream(engine());
    s.a = dnnl::memory(strided(rows, ws.k, lda, dt::f32), engine(), DNNL_MEMORY_NONE);
    Epilogue fused = epilogue;
    if (ldc == ws.n) {
      s.c = dnnl::memory(strided(rows, ws.n, ldc, dt::f32), engine(), DNNL_MEMORY_NONE);
    } else {
      s.dense.assign(static_cast<size_t>(rows * ws.n), 0.0f);
      s.c = dnnl::memory(strided(rows, ws.n, ws.n, dt::f32), engine(), s.dense.data());
      if (epilogue == Epilogue::kAccumulate) fused = Epilogue::kStore;
    }
    dnnl::memory src = s.a;
    if (ws.precision == Precision::kBf16) {
      s.a_compute = dnnl::memory(strided(rows, ws.k, ws.k, dt::bf16), engine());
      s.to_compute = dnnl::reorder(s.a, s.a_compute);
      src = s.a_compute;
    }
    const dnnl::matmul::primitive_desc pd =
        matmul_desc(src.get_desc(), ws.packed.get_desc(), ws.n, s.c.get_desc(), fused);
    s.matmul = dnnl::matmul(pd);
    s.implementation = pd.impl_info_str();
    s.scratchpad = dnnl::memory(pd.scratchpad_desc(), engine());
    s.args = {{DNNL_ARG_SRC, src},       {DNNL_ARG_WEIGHTS, ws.packed},     {DNNL_ARG_BIAS, ws.bias},
              {DNNL_ARG_DST, s.c},       {DNNL_ARG_SCRATCHPAD, s.scratchpad}};
    return 0;
  });
}

OnednnGemm::~OnednnGemm() = default;
OnednnGemm::OnednnGemm(OnednnGemm&&) noexcept = default;
OnednnGemm& OnednnGemm::operator=(OnednnGemm&&) noexcept = default;

bool OnednnGemm::fits(const PackedLinear& w, int64_t panel_begin, int64_t panel_end, int64_t rows, int64_t lda,
                      int64_t ldc, Epilogue epilogue) const {
  const State& s = *state_;
  const OnednnWeights::State& ws = s.weights->state();
  return ws.source == &w && ws.panel_begin == panel_begin && ws.panel_end == panel_end && s.rows == rows &&
         s.lda == lda && s.ldc == ldc && s.epilogue == epilogue;
}

void OnednnGemm::run(const float* a, float* c) {
  State& s = *state_;
  SingleThreaded one;
  s.a.set_data_handle(const_cast<float*>(a));
  if (s.dense.empty()) s.c.set_data_handle(c);
  if (s.a_compute) s.to_compute.execute(s.stream, s.a, s.a_compute);
  s.matmul.execute(s.stream, s.args);
  s.stream.wait();
  if (s.dense.empty()) return;
  const int64_t n = s.weights->state().n;
  for (int64_t r = 0; r < s.rows; ++r) {
    const float* y = s.dense.data() + r * n;
    float* out = c + r * s.ldc;
    if (s.epilogue == Epilogue::kAccumulate)
      for (int64_t j = 0; j < n; ++j) out[j] += y[j];
    else
      std::copy(y, y + n, out);
  }
}

const char* OnednnGemm::implementation() const { return state_->implementation.c_str(); }

void cap_onednn_isa(std::optional<Isa> cap) {
  static std::once_flag once;
  std::call_once(once, [cap] {
    if (!cap) return;
    const dnnl::cpu_isa isa = *cap == Isa::kAvx512 ? dnnl::cpu_isa::avx512_core_bf16
                              : *cap == Isa::kAvx2 ? dnnl::cpu_isa::avx2
                                                   : dnnl::cpu_isa::sse41;
    // Refused once a primitive exists (libtorch may have made one first):
    // onednn_runs then keeps a run whose cap oneDNN exceeds on the hand kernels.
    dnnl_set_max_cpu_isa(static_cast<dnnl_cpu_isa_t>(isa));
  });
}

bool onednn_runs(Isa isa, Precision precision) {
  const unsigned bits = effective_isa_bits();
  if (isa == Isa::kPortable || (bits & ~allowed_bits(isa)) != 0) return false;
  if (precision == Precision::kBf16) return (bits & dnnl_cpu_isa_avx512_core_bf16) == dnnl_cpu_isa_avx512_core_bf16;
  return (bits & dnnl_cpu_isa_avx2) == dnnl_cpu_isa_avx2;
}

const char* onednn_isa_name() {
  switch (effective_isa_bits()) {
    case dnnl_cpu_isa_avx2: return "avx2";
    case dnnl_cpu_isa_avx2_vnni: return "avx2_vnni";
    case dnnl_cpu_isa_avx512_core: return "avx512_core";
    case dnnl_cpu_isa_avx512_core_vnni: return "avx512_core_vnni";
    case dnnl_cpu_isa_avx512_core_bf16: return "avx512_core_bf16";
    case dnnl_cpu_isa_avx512_core_amx: return "avx512_core_amx";
    default: return "other";
  }
}

#else  // built without oneDNN

struct OnednnWeights::State {};
struct OnednnGemm::State {};

[[noreturn]] static void no_onednn() { fail(ErrorCode::kInternal, "this build of the SDK has no oneDNN"); }

OnednnWeights::OnednnWeights(const PackedLinear&, int64_t, int64_t, int64_t, Precision) { no_onednn(); }
OnednnWeights::~OnednnWeights() = default;
OnednnGemm::OnednnGemm(const OnednnWeights&, int64_t, int64_t, int64_t, Epilogue) { no_onednn(); }
OnednnGemm::~OnednnGemm() = default;
OnednnGemm::OnednnGemm(OnednnGemm&&) noexcept = default;
OnednnGemm& OnednnGemm::operator=(OnednnGemm&&) noexcept = default;
bool OnednnGemm::fits(const PackedLinear&, int64_t, int64_t, int64_t, int64_t, int64_t, Epilogue) const {
  return false;
}
void OnednnGemm::run(const float*, float*) { no_onednn(); }
const char* OnednnGemm::implementation() const { return ""; }
void cap_onednn_isa(std::optional<Isa>) {}
bool onednn_runs(Isa, Precision) { return false; }
const char* onednn_isa_name() { return ""; }

#endif

}  // namespace c2g2::sampler::kernels
