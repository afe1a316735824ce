// The fast noise predictor against the official tensors and against the
// libtorch module: its kernels against float64 references, ε (conditional,
// unconditional, guided), random models and batches, thread counts, the
// instruction-set cap, and the official 500-step loop run through it; and
// the oneDNN GEMMs: float32 against the module, bfloat16 against float32.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "golden_pack.h"
#include "golden_tensors.h"
#include "model/latent_diffusion.h"
#include "model/model_pack.h"
#include "sampler/ddpm_sampler.h"
#include "sampler/fast_noise_predictor.h"
#include "sampler/kernels/aligned_buffer.h"
#include "sampler/generation_plan.h"
#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/onednn_gemm.h"
#include "sampler/window_sampler.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using model::ModelDims;
using sampler::FastNoisePredictor;
using sampler::kernels::Isa;
using sampler::FastNoisePredictorOptions;
using test::all_close;
using test::golden;

constexpr double kGuidance = 1.15;
constexpr double kTolerance = 1e-5;

// Every kernel set this machine can run.
std::vector<const sampler::kernels::KernelSet*> kernel_sets() {
  std::vector<const sampler::kernels::KernelSet*> sets{&sampler::kernels::portable_kernels()};
  if (const auto* avx2 = sampler::kernels::avx2_kernels()) sets.push_back(avx2);
  if (const auto* avx512 = sampler::kernels::avx512_kernels()) sets.push_back(avx512);
  return sets;
}

// Options selecting one kernel set: capped at its own instruction set.
FastNoisePredictorOptions options_for(const sampler::kernels::KernelSet& set, int threads = 0) {
  FastNoisePredictorOptions o;
  o.threads = threads;
  o.isa = set.isa;
  return o;
}

float* floats(torch::Tensor& t) { return t.data_ptr<float>(); }

torch::Tensor eps_of(FastNoisePredictor& fast, const torch::Tensor& x_t, const torch::Tensor& beta,
                     const torch::Tensor& context) {
  fast.prepare(context.contiguous().data_ptr<float>(), context.size(0));
  torch::Tensor x = x_t.contiguous(), b = beta.contiguous(), out = torch::empty_like(x);
  fast.eps(floats(x), floats(b), floats(out));
  return out;
}

struct Guided {
  torch::Tensor eps, raw;
};

Guided guided_of(FastNoisePredictor& fast, const torch::Tensor& x_t, const torch::Tensor& beta,
                 const torch::Tensor& uncond, const torch::Tensor& cond) {
  const torch::Tensor doubled = torch::cat({uncond, cond}).contiguous();
  fast.prepare(doubled.data_ptr<float>(), doubled.size(0));
  torch::Tensor x = x_t.contiguous(), b = beta.contiguous();
  Guided g{torch::empty_like(x), torch::empty({2 * x.size(0), x.size(1), x.size(2)})};
  fast.guided_eps(floats(x), floats(b), static_cast<float>(kGuidance), floats(g.eps), floats(g.raw));
  return g;
}

// ---------------------------------------------------------------- kernels

torch::Tensor pack_and_run(const sampler::kernels::KernelSet& set, const torch::Tensor& a, const torch::Tensor& w,
                           const torch::Tensor& bias, torch::Tensor c, sampler::kernels::Epilogue epilogue) {
  sampler::kernels::AlignedFloats storage(sampler::kernels::packed_floats(w.size(0), w.size(1)));
  const auto packed = sampler::kernels::pack_linear(w.data_ptr<float>(), w.size(0), w.size(1), 0, w.size(1),
                                                    bias.data_ptr<float>(), storage.data());
  // Two calls over a split panel range, as the thread team issues them.
  const int64_t half = packed.panel_count() / 2;
  set.gemm(a.data_ptr<float>(), a.size(1), a.size(0), packed, 0, half, c.data_ptr<float>(), c.size(1), epilogue);
  set.gemm(a.data_ptr<float>(), a.size(1), a.size(0), packed, half, packed.panel_count(), c.data_ptr<float>(),
           c.size(1), epilogue);
  return c;
}

TEST(FastKernels, GemmEpiloguesMatchFloat64) {
  torch::manual_seed(11);
  for (const auto* set : kernel_sets()) {
    for (int64_t rows : {1, 7, 12, 13, 34, 68}) {
      SCOPED_TRACE(std::string(set->name) + " rows " + std::to_string(rows));
      const torch::Tensor a = torch::randn({rows, 37}), w = torch::randn({96, 37}), bias = torch::randn({96});
      const torch::Tensor c0 = torch::randn({rows, 96});
      const torch::Tensor y = torch::addmm(bias.to(torch::kDouble), a.to(torch::kDouble), w.to(torch::kDouble).t());
      using sampler::kernels::Epilogue;
      EXPECT_TRUE(all_close(pack_and_run(*set, a, w, bias, torch::zeros_like(c0), Epilogue::kStore), y, 1e-5, 1e-5));
      EXPECT_TRUE(all_close(pack_and_run(*set, a, w, bias, c0.clone(), Epilogue::kAccumulate),
                            c0.to(torch::kDouble) + y, 1e-5, 1e-5));
      EXPECT_TRUE(
          all_close(pack_and_run(*set, a, w, bias, c0.clone(), Epilogue::kGelu), torch::gelu(y), 1e-5, 1e-5));
    }
  }
}

TEST(FastKernels, GeluAccurateOverTheWholeRange) {
  // Through an identity GEMM: c = GELU(x), for x from deep negative to large.
  const torch::Tensor x = torch::linspace(-12.0, 12.0, 32 * 301).reshape({301, 32});
  const torch::Tensor eye = torch::eye(32), zero = torch::zeros({32});
  const torch::Tensor exact = torch::gelu(x.to(torch::kDouble));
  for (const auto* set : kernel_sets()) {
    SCOPED_TRACE(set->name);
    torch::Tensor c = pack_and_run(*set, x, eye, zero, torch::zeros_like(x), sampler::kernels::Epilogue::kGelu);
    // 3e-7 absolute: float erf itself cancels in 1 + erf(x/√2) for x ≪ 0.
    EXPECT_TRUE(all_close(c, exact, 3e-7, 4e-7));
  }
}

TEST(FastKernels, LayerNormAndAttentionMatchFloat64) {
  torch::manual_seed(12);
  for (const auto* set : kernel_sets()) {
    SCOPED_TRACE(set->name);
    const torch::Tensor x = 3.0 * torch::randn({9, 256}) + 1.5, gamma = torch::randn({256}), beta = torch::randn({256});
    torch::Tensor y = torch::empty_like(x);
    set->layer_norm(x.data_ptr<float>(), 9, 256, gamma.data_ptr<float>(), beta.data_ptr<float>(), 1e-5f,
                    y.data_ptr<float>());
    const torch::Tensor ref = torch::layer_norm(x.to(torch::kDouble), {256}, gamma.to(torch::kDouble),
                                                beta.to(torch::kDouble), 1e-5);
    EXPECT_TRUE(all_close(y, ref, 1e-5, 1e-5));

    for (int64_t frames : {1, 5, 16, 34, 64})
      for (int64_t head_dim : {32, 64}) {
        SCOPED_TRACE("frames " + std::to_string(frames) + " head_dim " + std::to_string(head_dim));
        // q, k, v interleaved in rows of 3·head_dim, as the fused qkv writes them.
        const torch::Tensor qkv = 2.0 * torch::randn({frames, 3 * head_dim});
        torch::Tensor out = torch::full({frames, head_dim}, 7.0f);
        const float scale = 1.0f / std::sqrt(static_cast<float>(head_dim));
        const float* p = qkv.data_ptr<float>();
        set->attention(p, p + head_dim, p + 2 * head_dim, 3 * head_dim, frames, head_dim, scale,
                       out.data_ptr<float>(), head_dim);
        const auto parts = qkv.to(torch::kDouble).split(head_dim, 1);
        const torch::Tensor expected = torch::softmax(parts[0].matmul(parts[1].t()) * scale, -1).matmul(parts[2]);
        EXPECT_TRUE(all_close(out, expected, 1e-5, 1e-5));
      }
  }
}

TEST(FastKernels, SelectKernelsHonoursTheCap) {
  namespace k = sampler::kernels;
  const k::KernelSet* avx2 = k::avx2_kernels();
  const k::KernelSet* avx512 = k::avx512_kernels();
#if defined(__x86_64__)
  // Every x86-64 build compiles both vector sets; the CPU decides.
  EXPECT_EQ(avx2 != nullptr, __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
  EXPECT_EQ(avx512 != nullptr, static_cast<bool>(__builtin_cpu_supports("avx512f")));
#endif
  EXPECT_EQ(k::portable_kernels().isa, Isa::kPortable);
  if (avx2) EXPECT_EQ(avx2->isa, Isa::kAvx2);
  if (avx512) EXPECT_EQ(avx512->isa, Isa::kAvx512);
  // The fastest set at or below the cap.
  EXPECT_EQ(&k::select_kernels(Isa::kPortable), &k::portable_kernels());
  EXPECT_EQ(&k::select_kernels(Isa::kAvx2), avx2 ? avx2 : &k::portable_kernels());
  EXPECT_EQ(&k::select_kernels(Isa::kAvx512), avx512 ? avx512 : avx2 ? avx2 : &k::portable_kernels());
  EXPECT_EQ(k::best_isa(), avx512 ? Isa::kAvx512 : avx2 ? Isa::kAvx2 : Isa::kPortable);
}

// ---------------------------------------------------------- official tensors

TEST(FastNoisePredictorConformance, OfficialEpsilon) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/noise_predictor.safetensors");
  const model::LatentDiffusion ldm = test::golden_model_pack(dir)->ldm;
  const torch::Tensor x_t = golden(file, "input.x_t"), beta = golden(file, "input.beta");
  const torch::Tensor context = golden(file, "output.context"), uncond = ldm->null_context(2, 34);
  for (const auto* set : kernel_sets()) {
    SCOPED_TRACE(set->name);
    FastNoisePredictor fast(*ldm->diffusion_net->net, options_for(*set));
    EXPECT_TRUE(all_close(eps_of(fast, x_t, beta, context), golden(file, "output.eps_cond"), kTolerance, kTolerance));
    EXPECT_TRUE(all_close(eps_of(fast, x_t, beta, uncond), golden(file, "output.eps_uncond"), kTolerance, kTolerance));
    const Guided g = guided_of(fast, x_t, beta, uncond, context);
    EXPECT_TRUE(all_close(g.raw.slice(0, 0, 2), golden(file, "output.eps_uncond_batched"), kTolerance, kTolerance));
    EXPECT_TRUE(all_close(g.raw.slice(0, 2, 4), golden(file, "output.eps_cond_batched"), kTolerance, kTolerance));
    EXPECT_TRUE(all_close(g.eps, golden(file, "output.eps_cfg"), kTolerance, kTolerance));
  }
}

TEST(FastNoisePredictorConformance, SamplerRunTakesAVectorSetUnderItsCap) {
  C2G2_GOLDEN_OR_SKIP(dir);
  const auto pack = test::golden_model_pack(dir);
  GenerationPlan plan;
  plan.sampler = SamplerKind::kDdim;  // no re-spaced schedule to build
  plan.steps = 50;
  for (Isa cap : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) {
    plan.kernel_isa = cap;
    const sampler::SamplerRun run(*pack, plan);
    const auto& expected = sampler::kernels::select_kernels(cap);
    SCOPED_TRACE(expected.name);
    // The portable kernels are slower than the modules: then the modules run.
    if (expected.isa == Isa::kPortable) {
      EXPECT_EQ(run.fast_predictor(), nullptr);
    } else {
      ASSERT_NE(run.fast_predictor(), nullptr);
      EXPECT_STREQ(run.fast_predictor()->kernel_name(), expected.name);
    }
  }
  plan.kernel_isa = Isa::kAvx512;
  plan.fast_kernels = false;
  EXPECT_EQ(sampler::SamplerRun(*pack, plan).fast_predictor(), nullptr);
}

// ------------------------------------------------------- the libtorch module

// A model whose every parameter matters: the init zeroes the biases and sets
// the LayerNorms to (1, 0), so these (the 1-D parameters) get + 0.1·N(0, 1),
// as the golden weights did.
model::NoisePredictor random_predictor(const ModelDims& dims, uint64_t seed) {
  torch::manual_seed(seed);
  model::NoisePredictor net(dims);
  torch::NoGradGuard no_grad;
  for (auto& p : net->parameters())
    if (p.dim() == 1) p.add_(0.1 * torch::randn_like(p));
  return net;
}

struct Inputs {
  torch::Tensor x_t, beta, context;
};

Inputs random_inputs(const ModelDims& dims, int64_t batch) {
  return {torch::randn({batch, dims.frames, dims.latent_dim}), torch::rand({batch}) * 0.02 + 1e-4,
          torch::randn({batch, dims.frames, dims.context_dim()})};
}

TEST(FastNoisePredictorVsModule, RandomModelsAndBatches) {
  torch::NoGradGuard no_grad;
  for (const ModelDims& dims : {ModelDims::ted_expressive(), ModelDims::ted_gesture()}) {
    model::NoisePredictor net = random_predictor(dims, 21 + dims.latent_dim);
    for (const auto* set : kernel_sets()) {
      FastNoisePredictor fast(*net, options_for(*set));
      ASSERT_STREQ(fast.kernel_name(), set->name);
      ASSERT_EQ(fast.latent_dim(), dims.latent_dim);
      ASSERT_EQ(fast.context_dim(), dims.context_dim());
      for (int64_t batch : {1, 2, 4}) {
        SCOPED_TRACE(std::string(set->name) + " d " + std::to_string(dims.latent_dim) + " batch " +
                     std::to_string(batch));
        const Inputs in = random_inputs(dims, batch);
        EXPECT_TRUE(all_close(eps_of(fast, in.x_t, in.beta, in.context), net(in.x_t, in.beta, in.context),
                              kTolerance, kTolerance));
        // Guided: the module on the doubled batch, as GuidedDenoiser runs it.
        const torch::Tensor uncond = torch::randn({1, 1, dims.context_dim()}).expand_as(in.context);
        const torch::Tensor raw = net(torch::cat({in.x_t, in.x_t}), torch::cat({in.beta, in.beta}),
                                      torch::cat({uncond, in.context}));
        const torch::Tensor e_u = raw.slice(0, 0, batch), e_c = raw.slice(0, batch, 2 * batch);
        const Guided g = guided_of(fast, in.x_t, in.beta, uncond, in.context);
        EXPECT_TRUE(all_close(g.raw, raw, kTolerance, kTolerance));
        EXPECT_TRUE(all_close(g.eps, e_u + kGuidance * (e_c - e_u), kTolerance, kTolerance));
      }
    }
  }
}

// Bit for bit: every output sums its products in one order whatever the
// split (samples or columns between threads), so a seeded take is the same on
// any machine's core count.
TEST(FastNoisePredictorVsModule, ThreadCountsGiveIdenticalEps) {
  torch::NoGradGuard no_grad;
  const ModelDims dims = ModelDims::ted_expressive();
  model::NoisePredictor net = random_predictor(dims, 31);
  for (const auto* set : kernel_sets()) {
    FastNoisePredictor one(*net, options_for(*set, 1));
    ASSERT_EQ(one.threads(), 1);
    // 3 threads: an uneven split of the 8 heads, and an idle thread at batch 2.
    for (int threads : {2, 3}) {
      FastNoisePredictor many(*net, options_for(*set, threads));
      ASSERT_EQ(many.threads(), threads);
      for (int64_t batch : {1, 2, 4}) {
        SCOPED_TRACE(std::string(set->name) + " threads " + std::to_string(threads) + " batch " +
                     std::to_string(batch));
        const Inputs in = random_inputs(dims, batch);
        EXPECT_TRUE(torch::equal(eps_of(many, in.x_t, in.beta, in.context), eps_of(one, in.x_t, in.beta, in.context)));
        const torch::Tensor uncond = torch::randn({1, 1, dims.context_dim()}).expand_as(in.context);
        EXPECT_TRUE(torch::equal(guided_of(many, in.x_t, in.beta, uncond, in.context).eps,
                                 guided_of(one, in.x_t, in.beta, uncond, in.context).eps));
      }
    }
  }
}

TEST(FastNoisePredictorVsModule, RejectsMisuse) {
  model::NoisePredictor net = random_predictor(ModelDims::ted_expressive(), 41);
  FastNoisePredictor fast(*net);
  std::vector<float> x(34 * 128), beta(1), out(34 * 128), context(34 * 160);
  EXPECT_THROW(fast.eps(x.data(), beta.data(), out.data()), Error);
  fast.prepare(context.data(), 1);
  EXPECT_THROW(fast.guided_eps(x.data(), beta.data(), 1.0f, out.data()), Error);  // odd batch
  EXPECT_THROW(fast.prepare(context.data(), 0), Error);
}

// The official 50-step, 500-step and repaint loops through the fused path are
// in test_sampler_conformance.cpp (SamplerConformanceBothPaths/fused).

// ------------------------------------------- oneDNN: float32 and bfloat16

namespace bf16 {

using sampler::kernels::Precision;

FastNoisePredictorOptions onednn_options(Precision precision, Isa isa = Isa::kAvx512, int threads = 0) {
  FastNoisePredictorOptions o;
  o.threads = threads;
  o.isa = isa;
  o.precision = precision;
  o.onednn = true;
  return o;
}

// The largest |a − b| over the largest |b|: the error against the output's scale.
double relative_error(const torch::Tensor& a, const torch::Tensor& b) {
  return ((a - b).abs().max() / b.abs().max()).item<double>();
}

}  // namespace bf16

TEST(FastNoisePredictorOnednn, Float32MatchesTheModule) {
  using namespace bf16;
  if (!sampler::kernels::onednn_runs(Isa::kAvx512, Precision::kFp32)) GTEST_SKIP() << "no oneDNN float32 here";
  torch::NoGradGuard no_grad;
  const ModelDims dims = ModelDims::ted_expressive();
  model::NoisePredictor net = random_predictor(dims, 51);
  for (int threads : {1, 2}) {
    FastNoisePredictor fast(*net, onednn_options(Precision::kFp32, Isa::kAvx512, threads));
    ASSERT_TRUE(fast.uses_onednn());
    ASSERT_EQ(fast.precision(), Precision::kFp32);
    for (int64_t batch : {1, 2}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + " batch " + std::to_string(batch));
      const Inputs in = random_inputs(dims, batch);
      EXPECT_TRUE(all_close(eps_of(fast, in.x_t, in.beta, in.context), net(in.x_t, in.beta, in.context), kTolerance,
                            kTolerance));
    }
  }
}

// bf16 GEMMs (8-bit mantissas in, float32 sums out) against float32: ε of
// random models at the official widths and of the official model, plain and
// guided, against ε's largest value: 3.8e-3 measured on the official model
// (AMD EPYC Zen 5, AVX-512 bf16; the random models' worst is printed), 3e-2 allowed.
TEST(FastNoisePredictorBf16, EpsIsCloseToFloat32) {
  using namespace bf16;
  if (!sampler::kernels::onednn_runs(Isa::kAvx512, Precision::kBf16)) GTEST_SKIP() << "no bf16 GEMMs on this CPU";
  torch::NoGradGuard no_grad;
  constexpr double kBf16Tolerance = 3e-2;
  const ModelDims dims = ModelDims::ted_expressive();
  model::NoisePredictor net = random_predictor(dims, 61);
  FastNoisePredictor exact(*net, FastNoisePredictorOptions{});
  double worst = 0.0;
  // 4 threads on the guided batch of 2: two threads share each sample's
  // layers, each computing a slice of their columns.
  for (int threads : {1, 2, 3, 4}) {
    FastNoisePredictor fast(*net, onednn_options(Precision::kBf16, Isa::kAvx512, threads));
    ASSERT_EQ(fast.precision(), Precision::kBf16);
    ASSERT_TRUE(fast.uses_onednn());
    for (int64_t batch : {1, 2}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + " batch " + std::to_string(batch));
      const Inputs in = random_inputs(dims, batch);
      const torch::Tensor want = eps_of(exact, in.x_t, in.beta, in.context);
      const torch::Tensor got = eps_of(fast, in.x_t, in.beta, in.context);
      const double error = relative_error(got, want);
      worst = std::max(worst, error);
      EXPECT_LT(error, kBf16Tolerance);
      EXPECT_GT(error, 0.0);  // the GEMMs did round to bf16
      const torch::Tensor uncond = torch::randn({1, 1, dims.context_dim()}).expand_as(in.context);
      EXPECT_LT(relative_error(guided_of(fast, in.x_t, in.beta, uncond, in.context).eps,
                               guided_of(exact, in.x_t, in.beta, uncond, in.context).eps),
                kBf16Tolerance);
    }
  }
  std::printf("bf16 eps against float32, random models: %.3g of the largest value at worst\n", worst);
}

TEST(FastNoisePredictorBf16, OfficialEpsIsCloseToFloat32) {
  using namespace bf16;
  C2G2_GOLDEN_OR_SKIP(dir);
  if (!sampler::kernels::onednn_runs(Isa::kAvx512, Precision::kBf16)) GTEST_SKIP() << "no bf16 GEMMs on this CPU";
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/noise_predictor.safetensors");
  const model::LatentDiffusion ldm = test::golden_model_pack(dir)->ldm;
  const torch::Tensor x_t = golden(file, "input.x_t"), beta = golden(file, "input.beta");
  const torch::Tensor context = golden(file, "output.context"), uncond = ldm->null_context(2, 34);
  FastNoisePredictor fast(*ldm->diffusion_net->net, onednn_options(Precision::kBf16));
  const double cond = relative_error(eps_of(fast, x_t, beta, context), golden(file, "output.eps_cond"));
  const double guided = relative_error(guided_of(fast, x_t, beta, uncond, context).eps, golden(file, "output.eps_cfg"));
  std::printf("bf16 eps against float32, official model: %.3g conditional, %.3g guided (of the largest value)\n",
              cond, guided);
  EXPECT_LT(cond, 3e-2);
  EXPECT_LT(guided, 3e-2);
}

// Under a cap without bf16 (AVX2), or with oneDNN's ISA above the run's cap,
// a bf16 request computes in float32: the same ε as the float32 predictor.
TEST(FastNoisePredictorBf16, FallsBackToFloat32WhereItCannotRun) {
  using namespace bf16;
  const auto* avx2 = sampler::kernels::avx2_kernels();
  if (!avx2) GTEST_SKIP() << "no AVX2 kernels here";
  torch::NoGradGuard no_grad;
  const ModelDims dims = ModelDims::ted_expressive();
  model::NoisePredictor net = random_predictor(dims, 71);
  FastNoisePredictor asked(*net, onednn_options(Precision::kBf16, Isa::kAvx2, 1));
  EXPECT_EQ(asked.precision(), Precision::kFp32);
  FastNoisePredictor plain(*net, options_for(*avx2, 1));
  const Inputs in = random_inputs(dims, 1);
  EXPECT_TRUE(torch::equal(eps_of(asked, in.x_t, in.beta, in.context), eps_of(plain, in.x_t, in.beta, in.context)));
}

}  // namespace
}  // namespace c2g2
