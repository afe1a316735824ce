// oneDNN's GEMM sites on slices of a layer's columns (what each thread
// computes when several threads share one sample's layers): the result in
// the slice's columns of a wider output, columns outside it untouched, every
// epilogue, and a JIT kernel rather than oneDNN's reference code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sampler/kernels/aligned_buffer.h"
#include "sampler/kernels/kernel_set.h"
#include "sampler/kernels/onednn_gemm.h"
#include "sampler/kernels/packed_linear.h"

namespace c2g2::sampler::kernels {
namespace {

constexpr int64_t kRows = 34, kIn = 256, kOut = 768;

std::vector<float> random_floats(int64_t n, unsigned seed, float scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, scale);
  std::vector<float> v(static_cast<size_t>(n));
  for (float& x : v) x = normal(rng);
  return v;
}

// bf16 rounds a and W to 8-bit mantissas: over 256 products of values ~0.05
// and ~1, sums differ from float32 by ~1e-2 at most.
double tolerance(Precision p) { return p == Precision::kBf16 ? 3e-2 : 1e-5; }

TEST(OnednnGemm, ColumnSlicesOfAWiderOutputMatchTheHandKernelsOnAJitKernel) {
  const std::vector<float> weight = random_floats(kOut * kIn, 1, 0.05f), bias = random_floats(kOut, 2, 0.1f);
  const std::vector<float> a = random_floats(kRows * kIn, 3, 1.0f), before = random_floats(kRows * kOut, 4, 1.0f);
  AlignedFloats storage(packed_floats(kOut, kIn));
  const PackedLinear w = pack_linear(weight.data(), kOut, kIn, 0, kIn, bias.data(), storage.data());
  const KernelSet& hand = select_kernels(Isa::kAvx512);
  int tried = 0;
  for (const Precision precision : {Precision::kFp32, Precision::kBf16}) {
    if (!onednn_runs(hand.isa, precision)) continue;
    for (const Epilogue epilogue : {Epilogue::kStore, Epilogue::kAccumulate, Epilogue::kGelu}) {
      // The whole layer, and a slice in the middle (panels 4..12 of 24).
      for (const auto& [begin, end] : {std::pair<int64_t, int64_t>{0, 24}, {4, 12}}) {
        SCOPED_TRACE(std::string(precision == Precision::kBf16 ? "bf16" : "fp32") + " epilogue " +
                     std::to_string(static_cast<int>(epilogue)) + " panels " + std::to_string(begin) + ".." +
                     std::to_string(end));
        ++tried;
        const OnednnWeights packed(w, begin, end, kRows, precision);
        OnednnGemm site(packed, kRows, kIn, kOut, epilogue);
        EXPECT_NE(std::string(site.implementation()).rfind("ref", 0), 0u) << site.implementation();
        std::vector<float> got = before, want = before;
        site.run(a.data(), got.data() + begin * kPanel);
        hand.gemm(a.data(), kIn, kRows, w, begin, end, want.data(), kOut, epilogue);
        double worst = 0.0;
        for (int64_t r = 0; r < kRows; ++r)
          for (int64_t n = 0; n < kOut; ++n) {
            const size_t i = static_cast<size_t>(r * kOut + n);
            if (n < begin * kPanel || n >= end * kPanel)
              ASSERT_EQ(got[i], before[i]) << "row " << r << " column " << n << " is outside the slice";
            else
              worst = std::max(worst, static_cast<double>(std::abs(got[i] - want[i])));
          }
        EXPECT_LT(worst, tolerance(precision));
        if (precision == Precision::kBf16) EXPECT_GT(worst, 0.0);  // it did round to bf16
      }
    }
  }
  if (tried == 0) GTEST_SKIP() << "oneDNN does not run here";
}

}  // namespace
}  // namespace c2g2::sampler::kernels
