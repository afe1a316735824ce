// The fused predictor's GEMMs, one thread, the kernel set the runtime selects
// against oneDNN's matmul (f32, weights reordered once into oneDNN's own
// blocked layout, the same epilogues as post-ops), on the official TED
// Expressive shapes of a guided step, and oneDNN in bfloat16: 68 rows (a window's 34 frames, doubled
// for classifier-free guidance) times each Linear. oneDNN picks its ISA at
// run time; cap it with DNNL_MAX_CPU_ISA (e.g. AVX2) to compare on an AVX2
// machine's instructions. Run with OMP_NUM_THREADS=1 so both use one core.
#include <benchmark/benchmark.h>

#include <oneapi/dnnl/dnnl.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "sampler/kernels/aligned_buffer.h"
#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/packed_linear.h"

namespace {

using namespace c2g2::sampler::kernels;

constexpr int64_t kRows = 68;

struct Shape {
  int64_t in, out;
  Epilogue epilogue;
};

// args: in, out, epilogue (0 store, 1 accumulate, 2 GELU)[, the fused kernels' ISA cap (Isa)]
Shape shape_of(const benchmark::State& state) {
  return {state.range(0), state.range(1), static_cast<Epilogue>(state.range(2))};
}

std::vector<float> random_floats(int64_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 0.05f);
  std::vector<float> v(static_cast<size_t>(n));
  for (float& x : v) x = normal(rng);
  return v;
}

void report(benchmark::State& state, const Shape& s) {
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * kRows * s.in * s.out * static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

void BM_Gemm_Runtime(benchmark::State& state) {
  const Shape s = shape_of(state);
  const std::vector<float> weight = random_floats(s.out * s.in, 1), bias = random_floats(s.out, 2);
  AlignedFloats a(kRows * s.in), c(kRows * s.out), storage(packed_floats(s.out, s.in));
  const std::vector<float> input = random_floats(kRows * s.in, 3);
  std::copy(input.begin(), input.end(), a.data());
  const PackedLinear w = pack_linear(weight.data(), s.out, s.in, 0, s.in, bias.data(), storage.data());
  const KernelSet& kernels = select_kernels(static_cast<Isa>(state.range(3)));
  for (auto _ : state) {
    kernels.gemm(a.data(), s.in, kRows, w, 0, w.panel_count(), c.data(), s.out, s.epilogue);
    benchmark::DoNotOptimize(c.data());
  }
  state.SetLabel(kernels.name);
  report(state, s);
}

void onednn_gemm(benchmark::State& state, dnnl::memory::data_type compute) {
  using dt = dnnl::memory::data_type;
  using tag = dnnl::memory::format_tag;
  const Shape s = shape_of(state);
  dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  dnnl::stream stream(engine);
  const dnnl::memory::desc a_md({kRows, s.in}, compute, tag::ab);
  const dnnl::memory::desc a_f32({kRows, s.in}, dt::f32, tag::ab);
  const dnnl::memory::desc w_any({s.in, s.out}, compute, tag::any);
  const dnnl::memory::desc w_md({s.in, s.out}, dt::f32, tag::ba);  // torch's out × in, read as in × out
  const dnnl::memory::desc b_md({1, s.out}, dt::f32, tag::ab);
  const dnnl::memory::desc c_md({kRows, s.out}, dt::f32, tag::ab);
  dnnl::post_ops ops;
  if (s.epilogue == Epilogue::kAccumulate) ops.append_sum(1.0f);
  if (s.epilogue == Epilogue::kGelu) ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_gelu_erf, 0.0f, 0.0f);
  dnnl::primitive_attr attr;
  attr.set_post_ops(ops);
  const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(a_md, w_any, b_md, c_md), attr, engine);
  std::vector<float> weight = random_floats(s.out * s.in, 1), bias = random_floats(s.out, 2),
                     input = random_floats(kRows * s.in, 3), out(static_cast<size_t>(kRows * s.out));
  dnnl::memory user_w(w_md, engine, weight.data()), packed_w(pd.weights_desc(), engine);
  dnnl::reorder(user_w, packed_w).execute(stream, user_w, packed_w);
  dnnl::memory a_user(a_f32, engine, input.data()), a(a_md, engine), b(b_md, engine, bias.data()),
      c(c_md, engine, out.data());
  const dnnl::matmul matmul(pd);
  // The activations arrive in float32: a bf16 GEMM converts them on every call.
  const bool convert = compute != dt::f32;
  if (!convert) a = a_user;
  const dnnl::reorder to_compute = convert ? dnnl::reorder(a_user, a) : dnnl::reorder();
  for (auto _ : state) {
    if (convert) to_compute.execute(stream, a_user, a);
    matmul.execute(stream, {{DNNL_ARG_SRC, a}, {DNNL_ARG_WEIGHTS, packed_w}, {DNNL_ARG_BIAS, b}, {DNNL_ARG_DST, c}});
    stream.wait();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(pd.impl_info_str());
  report(state, s);
}

void BM_Gemm_OneDnn(benchmark::State& state) { onednn_gemm(state, dnnl::memory::data_type::f32); }
// bfloat16 weights and activations, float32 accumulation and output.
void BM_Gemm_OneDnnBf16(benchmark::State& state) { onednn_gemm(state, dnnl::memory::data_type::bf16); }

// The Linears of a transformer block and the input and head layers.
const int64_t kShapes[][3] = {
    {256, 768, 0},   // qkv
    {256, 256, 1},   // attention projection, residual
    {256, 1024, 2},  // MLP fc1, GELU
    {1024, 256, 1},  // MLP fc2, residual
    {128, 256, 0},   // the latent part of the input Linear
    {256, 128, 0},   // head
};

void shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"in", "out", "epilogue"});
  for (const auto& s : kShapes) b->Args({s[0], s[1], s[2]});
}

// The fused kernels at each ISA this CPU runs.
void shapes_per_isa(benchmark::internal::Benchmark* b) {
  b->ArgNames({"in", "out", "epilogue", "isa"});
  for (const Isa isa : {Isa::kAvx512, Isa::kAvx2})
    if (static_cast<int>(isa) <= static_cast<int>(best_isa()))
      for (const auto& s : kShapes) b->Args({s[0], s[1], s[2], static_cast<int64_t>(isa)});
}

BENCHMARK(BM_Gemm_Runtime)->Apply(shapes_per_isa);
BENCHMARK(BM_Gemm_OneDnn)->Apply(shapes);
BENCHMARK(BM_Gemm_OneDnnBf16)->Apply(shapes);

}  // namespace

BENCHMARK_MAIN();
