// The instruction-set cap of the fused kernels: the words it takes, and that a
// run's cap and $C2G2_ISA only ever lower what the CPU runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "core/error.h"
#include "sampler/isa_setting.h"
#include "scoped_environment.h"

namespace c2g2 {
namespace {

// $C2G2_ISA for one test.
class IsaEnvironment : public test::ScopedEnvironment {
 public:
  explicit IsaEnvironment(const char* value) : ScopedEnvironment("C2G2_ISA", value) {}
};

TEST(IsaSetting, ParsesTheWordsInAnyCaseAndRefusesOthersNamingThem) {
  EXPECT_EQ(parse_isa("native", "--isa"), std::nullopt);
  EXPECT_EQ(parse_isa("", "--isa"), std::nullopt);
  EXPECT_EQ(parse_isa("AVX2", "--isa"), Isa::kAvx2);
  EXPECT_EQ(parse_isa("avx512", "--isa"), Isa::kAvx512);
  EXPECT_EQ(parse_isa("Portable", "--isa"), Isa::kPortable);
  for (const Isa isa : {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}) EXPECT_EQ(parse_isa(isa_name(isa), "x"), isa);
  try {
    parse_isa("sse4", "--isa");
    ADD_FAILURE() << "sse4 taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_EQ(std::string(e.what()), "--isa is 'sse4': expected native, avx512, avx2 or portable");
  }
}

TEST(IsaSetting, TheRunsCapAndTheEnvironmentOnlyLowerWhatTheCpuRuns) {
  const Isa best = sampler::kernels::best_isa();
  {
    const IsaEnvironment none(nullptr);
    EXPECT_EQ(effective_isa(std::nullopt), best);
    EXPECT_EQ(effective_isa(Isa::kAvx512), best);  // a cap above the CPU gives the CPU's
    EXPECT_EQ(effective_isa(Isa::kPortable), Isa::kPortable);
    EXPECT_EQ(effective_isa(Isa::kAvx2), std::min(best, Isa::kAvx2));
  }
  {
    const IsaEnvironment avx2("avx2");
    EXPECT_EQ(effective_isa(std::nullopt), std::min(best, Isa::kAvx2));
    EXPECT_EQ(effective_isa(Isa::kAvx512), std::min(best, Isa::kAvx2));
    EXPECT_EQ(effective_isa(Isa::kPortable), Isa::kPortable);  // the lower of the two
  }
  {
    const IsaEnvironment native("native");
    EXPECT_EQ(effective_isa(std::nullopt), best);
  }
  {
    const IsaEnvironment bad("fast");
    try {
      effective_isa(std::nullopt);
      ADD_FAILURE() << "C2G2_ISA=fast taken";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("the environment variable C2G2_ISA is 'fast'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(IsaSetting, NamesWhatRunsTheNoisePredictor) {
  EXPECT_STREQ(planned_kernels(ComputeDevice::kCpu, true, Isa::kAvx512), "avx512");
  EXPECT_STREQ(planned_kernels(ComputeDevice::kCpu, true, Isa::kAvx2), "avx2");
  EXPECT_STREQ(planned_kernels(ComputeDevice::kCpu, true, Isa::kPortable), "libtorch");
  EXPECT_STREQ(planned_kernels(ComputeDevice::kCpu, false, Isa::kAvx512), "libtorch");
  EXPECT_STREQ(planned_kernels(ComputeDevice::kCuda, true, Isa::kAvx512), "libtorch");  // the module, on the GPU
}

}  // namespace
}  // namespace c2g2
