// The precision of the fused kernels' GEMMs: the words it takes, that a run's
// own choice wins over $C2G2_PRECISION, that a bad $C2G2_PRECISION is refused
// naming it, and that bf16 falls back to float32 wherever it cannot run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "core/error.h"
#include "sampler/kernels/onednn_gemm.h"
#include "sampler/precision_setting.h"
#include "scoped_environment.h"

namespace c2g2 {
namespace {

using sampler::kernels::Isa;

TEST(PrecisionSetting, ParsesTheWordsAndRefusesOthersNamingTheSource) {
  EXPECT_EQ(parse_precision("", "--precision"), std::nullopt);
  EXPECT_EQ(parse_precision("default", "--precision"), std::nullopt);
  EXPECT_EQ(parse_precision("FP32", "--precision"), Precision::kFp32);
  EXPECT_EQ(parse_precision("bf16", "--precision"), Precision::kBf16);
  for (const Precision p : {Precision::kFp32, Precision::kBf16}) EXPECT_EQ(parse_precision(precision_name(p), "x"), p);
  try {
    parse_precision("fp16", "--precision");
    ADD_FAILURE() << "fp16 taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_EQ(std::string(e.what()), "--precision is 'fp16': expected fp32, bf16 or default");
  }
}

TEST(PrecisionSetting, TheRunsChoiceWinsOverTheEnvironmentAndBf16OnlyWhereItRuns) {
  const bool bf16_here = sampler::kernels::onednn_runs(Isa::kAvx512, Precision::kBf16);
  const Precision bf16_or_fp32 = bf16_here ? Precision::kBf16 : Precision::kFp32;
  {
    test::ScopedEnvironment env("C2G2_PRECISION", nullptr);
    EXPECT_EQ(effective_precision(std::nullopt, true, Isa::kAvx512), Precision::kFp32);  // the default
    EXPECT_EQ(effective_precision(Precision::kBf16, true, Isa::kAvx512), bf16_or_fp32);
    // Fallbacks: no fused kernels, an ISA cap without bf16.
    EXPECT_EQ(effective_precision(Precision::kBf16, false, Isa::kAvx512), Precision::kFp32);
    EXPECT_EQ(effective_precision(Precision::kBf16, true, Isa::kAvx2), Precision::kFp32);
    EXPECT_EQ(effective_precision(Precision::kBf16, true, Isa::kPortable), Precision::kFp32);
  }
  {
    test::ScopedEnvironment env("C2G2_PRECISION", "bf16");
    EXPECT_EQ(effective_precision(std::nullopt, true, Isa::kAvx512), bf16_or_fp32);
    EXPECT_EQ(effective_precision(Precision::kFp32, true, Isa::kAvx512), Precision::kFp32);
  }
  {
    test::ScopedEnvironment env("C2G2_PRECISION", "fp32");
    EXPECT_EQ(effective_precision(Precision::kBf16, true, Isa::kAvx512), bf16_or_fp32);
  }
  {
    test::ScopedEnvironment env("C2G2_PRECISION", "half");
    try {
      effective_precision(Precision::kFp32, true, Isa::kAvx512);
      ADD_FAILURE() << "C2G2_PRECISION=half taken";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the environment variable C2G2_PRECISION is 'half'"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace c2g2
