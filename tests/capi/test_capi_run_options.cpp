// The per-run options struct, the option limits and cancellation through the
// C ABI, on the shipped model with generated speech.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "c2g2/c2g2.h"

namespace {

#define ASSERT_C2G2_OK(call) ASSERT_EQ((call), C2G2_OK) << c2g2_last_error_message()

std::string last_error() { return c2g2_last_error_message(); }

class RunOptions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ASSERT_C2G2_OK(c2g2_model_load_from_file(C2G2_DEFAULT_MODEL_DIR, &model_)); }
  static void TearDownTestSuite() {
    c2g2_model_destroy(model_);
    model_ = nullptr;
  }
  void SetUp() override {
    ASSERT_C2G2_OK(c2g2_session_create(model_, &session_));
    std::vector<float> speech(2 * 16000);
    for (size_t i = 0; i < speech.size(); ++i)
      speech[i] = float(0.3 * std::sin(2 * M_PI * 4.0 * i / 16000.0) * std::sin(2 * M_PI * 170.0 * i / 16000.0));
    ASSERT_C2G2_OK(c2g2_session_set_speech_samples(session_, speech.data(), int64_t(speech.size()), 1, 16000));
  }
  void TearDown() override { c2g2_session_destroy(session_); }

  static c2g2_run_options fast() {
    c2g2_run_options o;
    c2g2_run_options_init(&o);
    o.sampler = C2G2_SAMPLER_DDIM;
    o.steps = 2;
    o.threads = 1;  // spinning thread teams are slow on a loaded machine
    return o;
  }

  // The run's provenance entry `key`, or the error message.
  std::string run(const c2g2_run_options* options, const char* key) {
    c2g2_motion* take = nullptr;
    if (c2g2_session_generate_with_options(session_, options, &take, nullptr) != C2G2_OK) return "error: " + last_error();
    const char* value = nullptr;
    std::string out = c2g2_motion_provenance(take, key, &value) == C2G2_OK ? value : "no " + std::string(key);
    c2g2_motion_destroy(take);
    return out;
  }

  static c2g2_model* model_;
  c2g2_session* session_ = nullptr;
};
c2g2_model* RunOptions::model_ = nullptr;

TEST_F(RunOptions, InitSetsEveryFieldToItsDefault) {
  c2g2_run_options o;
  std::memset(&o, 0x55, sizeof o);
  c2g2_run_options_init(&o);
  EXPECT_EQ(o.struct_size, sizeof o);
  EXPECT_EQ(o.sampler, C2G2_SAMPLER_DEFAULT);
  EXPECT_EQ(o.threads, -1);
  EXPECT_EQ(o.steps, 0);
  EXPECT_LT(o.ddim_eta, 0.0);
  EXPECT_LT(o.guidance_scale, 0.0);
  EXPECT_EQ(o.seed, C2G2_SEED_DEFAULT);
  EXPECT_EQ(o.as_run, 0);
  EXPECT_EQ(o.fast_kernels, 1);
  EXPECT_EQ(o.pin_radius, 0);
  EXPECT_EQ(o.isa, C2G2_ISA_NATIVE);
  EXPECT_EQ(o.precision, C2G2_PRECISION_DEFAULT);
  EXPECT_EQ(o.device, C2G2_DEVICE_CPU);
}

// The CPU by default, recorded; CUDA runs where libtorch has it and a GPU is
// visible, and is otherwise refused by the run, saying why.
TEST_F(RunOptions, ADeviceIsRecordedAndCudaWithoutItIsAClearError) {
  c2g2_run_options o = fast();
  EXPECT_EQ(run(&o, "device"), "cpu");
  o.device = C2G2_DEVICE_CUDA;
  const std::string cuda = run(&o, "device");
  if (cuda != "cuda") EXPECT_NE(cuda.find("CUDA is not available"), std::string::npos) << cuda;
  o.device = 2;
  EXPECT_NE(run(&o, "device").find("options->device"), std::string::npos);
  ASSERT_C2G2_OK(c2g2_session_set_sampler(session_, C2G2_SAMPLER_DDIM));
  ASSERT_C2G2_OK(c2g2_session_set_steps(session_, 2));
  ASSERT_C2G2_OK(c2g2_session_set_device(session_, C2G2_DEVICE_CUDA));
  EXPECT_EQ(run(nullptr, "device"), cuda);  // the sticky choice, the same outcome
  EXPECT_EQ(c2g2_session_set_device(session_, -1), C2G2_INVALID_ARGUMENT);
  ASSERT_C2G2_OK(c2g2_session_set_device(session_, C2G2_DEVICE_CPU));
  EXPECT_EQ(run(nullptr, "device"), "cpu");
}

TEST_F(RunOptions, APrecisionIsTakenWhereTheCpuRunsItAndRecorded) {
  int32_t bf16 = -1, fp32 = -1;
  ASSERT_C2G2_OK(c2g2_kernel_precision(C2G2_PRECISION_BF16, &bf16));
  ASSERT_C2G2_OK(c2g2_kernel_precision(C2G2_PRECISION_FP32, &fp32));
  EXPECT_EQ(fp32, C2G2_PRECISION_FP32);
  EXPECT_TRUE(bf16 == C2G2_PRECISION_BF16 || bf16 == C2G2_PRECISION_FP32);  // fp32 where the CPU has no bf16
  EXPECT_EQ(c2g2_kernel_precision(3, &fp32), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_kernel_precision(C2G2_PRECISION_BF16, nullptr), C2G2_INVALID_ARGUMENT);
  c2g2_run_options o = fast();
  EXPECT_EQ(run(&o, "precision"), "fp32");
  o.precision = C2G2_PRECISION_BF16;
  EXPECT_EQ(run(&o, "precision"), bf16 == C2G2_PRECISION_BF16 ? "bf16" : "fp32");
  o.isa = C2G2_ISA_AVX2;  // no bf16 under an AVX2 cap: float32
  EXPECT_EQ(run(&o, "precision"), "fp32");
  o.isa = C2G2_ISA_NATIVE;
  o.precision = 7;
  EXPECT_NE(run(&o, "precision").find("options->precision"), std::string::npos);
  // The session's sticky choice, for runs that pass no options.
  ASSERT_C2G2_OK(c2g2_session_set_sampler(session_, C2G2_SAMPLER_DDIM));
  ASSERT_C2G2_OK(c2g2_session_set_steps(session_, 2));
  ASSERT_C2G2_OK(c2g2_session_set_precision(session_, C2G2_PRECISION_BF16));
  EXPECT_EQ(run(nullptr, "precision"), bf16 == C2G2_PRECISION_BF16 ? "bf16" : "fp32");
  EXPECT_EQ(c2g2_session_set_precision(session_, -1), C2G2_INVALID_ARGUMENT);
}

TEST_F(RunOptions, AnIsaCapLowersTheKernelsARunUsesAndIsRecorded) {
  int32_t native = -1, capped = -1, portable = -1;
  ASSERT_C2G2_OK(c2g2_kernel_isa(C2G2_ISA_NATIVE, &native));
  ASSERT_C2G2_OK(c2g2_kernel_isa(C2G2_ISA_AVX2, &capped));
  ASSERT_C2G2_OK(c2g2_kernel_isa(C2G2_ISA_PORTABLE, &portable));
  EXPECT_GE(native, capped);
  EXPECT_LE(capped, C2G2_ISA_AVX2);
  EXPECT_EQ(portable, C2G2_ISA_PORTABLE);
  EXPECT_EQ(c2g2_kernel_isa(9, &native), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_kernel_isa(C2G2_ISA_NATIVE, nullptr), C2G2_INVALID_ARGUMENT);
  const auto name = [](int32_t isa) {
    return isa == C2G2_ISA_AVX512 ? "avx512" : isa == C2G2_ISA_AVX2 ? "avx2" : "libtorch";
  };
  c2g2_run_options o = fast();
  EXPECT_EQ(run(&o, "kernels"), name(native));
  o.isa = C2G2_ISA_AVX2;
  EXPECT_EQ(run(&o, "kernels"), name(capped));
  o.isa = C2G2_ISA_PORTABLE;
  EXPECT_EQ(run(&o, "kernels"), "libtorch");
  o.isa = 4;
  EXPECT_NE(run(&o, "kernels").find("options->isa"), std::string::npos);
  // The session's sticky cap, for runs that pass no options.
  ASSERT_C2G2_OK(c2g2_session_set_sampler(session_, C2G2_SAMPLER_DDIM));
  ASSERT_C2G2_OK(c2g2_session_set_steps(session_, 2));
  ASSERT_C2G2_OK(c2g2_session_set_isa(session_, C2G2_ISA_AVX2));
  EXPECT_EQ(run(nullptr, "kernels"), name(capped));
  EXPECT_EQ(c2g2_session_set_isa(session_, -1), C2G2_INVALID_ARGUMENT);
}

TEST_F(RunOptions, AnAvx2CappedTakeMatchesTheNativeOne) {
  int32_t capped = -1;
  ASSERT_C2G2_OK(c2g2_kernel_isa(C2G2_ISA_AVX2, &capped));
  if (capped != C2G2_ISA_AVX2) GTEST_SKIP() << "this CPU has no AVX2";
  std::vector<float> takes[2];
  for (int i = 0; i < 2; ++i) {
    c2g2_run_options o = fast();
    o.isa = i == 0 ? C2G2_ISA_NATIVE : C2G2_ISA_AVX2;
    c2g2_motion* take = nullptr;
    ASSERT_C2G2_OK(c2g2_session_generate_with_options(session_, &o, &take, nullptr));
    size_t n = 0;
    ASSERT_C2G2_OK(c2g2_motion_copy_dirs(take, nullptr, 0, &n));
    takes[i].resize(n);
    ASSERT_C2G2_OK(c2g2_motion_copy_dirs(take, takes[i].data(), n, &n));
    c2g2_motion_destroy(take);
  }
  ASSERT_EQ(takes[0].size(), takes[1].size());
  double worst = 0;
  for (size_t k = 0; k < takes[0].size(); ++k) worst = std::max(worst, double(std::fabs(takes[0][k] - takes[1][k])));
  EXPECT_LT(worst, 1e-3) << "the same computation on narrower registers, to float rounding";
}

TEST_F(RunOptions, LimitsComeFromThePackAndTheSdk) {
  c2g2_option_limits l;
  c2g2_option_limits_init(&l);
  ASSERT_C2G2_OK(c2g2_model_option_limits(model_, &l));
  double guidance = 0.0;
  ASSERT_C2G2_OK(c2g2_model_guidance_scale(model_, &guidance));
  EXPECT_EQ(l.default_sampler, C2G2_SAMPLER_DDPM);  // models/default's sampler_defaults
  EXPECT_EQ(l.default_ddpm_steps, 500);
  EXPECT_EQ(l.max_ddim_steps, 500);
  EXPECT_EQ(l.default_ddim_steps, 50);
  EXPECT_EQ(l.max_ddpm_steps, 100000);
  EXPECT_EQ(l.default_seed, 10u);
  EXPECT_DOUBLE_EQ(l.default_guidance_scale, guidance);
  EXPECT_DOUBLE_EQ(l.max_guidance_scale, 100.0);
  EXPECT_DOUBLE_EQ(l.max_ddim_eta, 1.0);
  EXPECT_EQ(l.min_pin_radius, 1);
  EXPECT_EQ(l.max_pin_radius, 60);
  EXPECT_EQ(l.default_pin_radius, 8);
  EXPECT_EQ(l.max_threads, 1024);
  l.struct_size = sizeof l + 8;
  EXPECT_EQ(c2g2_model_option_limits(model_, &l), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("newer"), std::string::npos) << last_error();
}

TEST_F(RunOptions, ARunsOptionsReplaceTheStickyOnesForThatRunOnly) {
  ASSERT_C2G2_OK(c2g2_session_set_sampler(session_, C2G2_SAMPLER_DDIM));
  ASSERT_C2G2_OK(c2g2_session_set_steps(session_, 3));
  ASSERT_C2G2_OK(c2g2_session_set_seed(session_, 1));
  ASSERT_C2G2_OK(c2g2_session_set_threads(session_, 1));
  c2g2_run_options o = fast();
  o.seed = 2;
  EXPECT_EQ(run(&o, "seed"), "2");
  EXPECT_EQ(run(&o, "steps"), "2");
  EXPECT_EQ(run(nullptr, "seed"), "1") << "NULL options: the sticky ones";
  EXPECT_EQ(run(nullptr, "steps"), "3");
  o.seed = C2G2_SEED_DEFAULT;
  EXPECT_EQ(run(&o, "seed"), "10") << "the pack's sampler_defaults.seed";
}

TEST_F(RunOptions, ARunChecksItsOptionsBeforeSampling) {
  c2g2_run_options o = fast();
  o.steps = 501;  // DDIM is bound by the pack's 500-step schedule
  EXPECT_NE(run(&o, "seed").find("DDIM takes 1 to 500 steps"), std::string::npos);
  o = fast();
  o.guidance_scale = std::nan("");
  EXPECT_NE(run(&o, "seed").find("guidance_scale is NaN"), std::string::npos);
  o = fast();
  o.sampler = 7;
  EXPECT_NE(run(&o, "seed").find("sampler"), std::string::npos);
  o = fast();
  o.pin_radius = 61;
  EXPECT_NE(run(&o, "seed").find("pin radius"), std::string::npos);
  o = fast();
  o.struct_size = sizeof o + 8;
  EXPECT_NE(run(&o, "seed").find("newer"), std::string::npos);
}

TEST_F(RunOptions, AnOlderSmallerStructGetsTheDefaultsOfWhatItLacks) {
  c2g2_run_options o = fast();
  o.struct_size = offsetof(c2g2_run_options, seed);
  o.seed = 3;  // outside the older struct: the pack's seed is used
  EXPECT_EQ(run(&o, "seed"), "10");
  o.struct_size = sizeof o;
  EXPECT_EQ(run(&o, "seed"), "3");
}

TEST_F(RunOptions, ACancelBetweenRunsDoesNotStopTheNextRun) {
  c2g2_run_options o = fast();
  ASSERT_C2G2_OK(c2g2_session_cancel(session_));
  EXPECT_EQ(run(&o, "seed"), "10");
  ASSERT_C2G2_OK(c2g2_session_cancel(session_));
  EXPECT_EQ(run(&o, "seed"), "10");
}

TEST_F(RunOptions, ACancelFromTheProgressCallbackStopsThatRunOnly) {
  struct Shared {
    c2g2_session* session;
  } shared{session_};
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(
      session_,
      [](int64_t done, int64_t, void* user) -> int32_t {
        if (done == 1) c2g2_session_cancel(static_cast<Shared*>(user)->session);
        return 0;
      },
      &shared));
  c2g2_run_options o = fast();
  o.steps = 4;
  c2g2_motion* take = nullptr;
  EXPECT_EQ(c2g2_session_generate_with_options(session_, &o, &take, nullptr), C2G2_CANCELLED);
  EXPECT_EQ(take, nullptr);
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(session_, nullptr, nullptr));
  EXPECT_EQ(run(&o, "steps"), "4") << "the next run is not cancelled";
}

}  // namespace
