// The C ABI's exception guard (sdk/runtime/capi/capi_guard.cpp, compiled into
// this test): what each kind of exception becomes, libtorch's own allocation
// failure included.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <new>
#include <stdexcept>
#include <string>

#include "capi/capi_guard.h"

namespace {

using c2g2::capi::guarded;

TEST(CApiGuard, TorchFailingToAllocateIsOutOfMemory) {
  // 4 TiB of floats: more than the machine has, so libtorch's CPU allocator throws.
  EXPECT_EQ(guarded("f", [] { at::empty({int64_t(1) << 40}); }), C2G2_OUT_OF_MEMORY);
  const std::string message = c2g2_last_error_message();
  EXPECT_EQ(message.rfind("f: out of memory: ", 0), 0u) << message;
  EXPECT_NE(message.find("can't allocate memory"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "libtorch's backtrace is left out: " << message;
}

TEST(CApiGuard, BadAllocIsOutOfMemory) {
  EXPECT_EQ(guarded("f", [] { throw std::bad_alloc(); }), C2G2_OUT_OF_MEMORY);
  EXPECT_STREQ(c2g2_last_error_message(), "f: out of memory");
}

TEST(CApiGuard, AnSdkErrorKeepsItsCodeAndWholeMessage) {
  EXPECT_EQ(guarded("f", [] { c2g2::fail(c2g2::ErrorCode::kParse, "a.json: line 1\nline 2"); }), C2G2_PARSE);
  EXPECT_STREQ(c2g2_last_error_message(), "f: a.json: line 1\nline 2");
}

TEST(CApiGuard, AnyOtherExceptionIsInternal) {
  EXPECT_EQ(guarded("f", [] { throw std::logic_error("broken"); }), C2G2_INTERNAL);
  EXPECT_STREQ(c2g2_last_error_message(), "f: internal error: broken");
  EXPECT_EQ(guarded("f", [] { throw 42; }), C2G2_INTERNAL);
  EXPECT_STREQ(c2g2_last_error_message(), "f: internal error (unknown exception)");
}

}  // namespace
