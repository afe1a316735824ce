#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "core/error.h"
#include "io/safetensors.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

std::string sample_file() {
  const float a[6] = {1, 2, 3, 4, 5, 6};
  const int64_t b[2] = {-7, 9};
  return encode_safetensors({{"a", DType::kF32, {2, 3}, a}, {"b", DType::kI64, {2}, b}}, {{"source", "unit test"}});
}

ErrorCode parse_error_code(const std::string& bytes) {
  try {
    SafetensorsFile::from_bytes(bytes, "hostile.safetensors");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hostile.safetensors"), std::string::npos) << e.what();
    return e.code();
  }
  return ErrorCode::kInternal;  // parsed although it should not have
}

TEST(Safetensors, RoundTripsTensorsAndMetadata) {
  const auto file = SafetensorsFile::from_bytes(sample_file(), "mem");
  ASSERT_EQ(file.tensors().size(), 2u);
  EXPECT_EQ(file.metadata().at("source"), "unit test");
  EXPECT_EQ(file.floats("a"), (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(file.int64s("b"), (std::vector<int64_t>{-7, 9}));
  EXPECT_EQ(file.at("a").shape_string(), "[2, 3]");
  EXPECT_NO_THROW(file.expect("a", DType::kF32, {2, 3}));
}

TEST(Safetensors, HeaderIsPaddedToEightBytes) {
  const std::string bytes = sample_file();
  uint64_t len = 0;
  std::memcpy(&len, bytes.data(), 8);
  EXPECT_EQ(len % 8, 0u);
}

TEST(Safetensors, WrongShapeOrDtypeNamesTheTensor) {
  const auto file = SafetensorsFile::from_bytes(sample_file(), "pack.safetensors");
  try {
    file.expect("a", DType::kF32, {3, 2});
    FAIL() << "shape mismatch accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
    EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[3, 2]"), std::string::npos);
  }
  EXPECT_THROW(file.int64s("a"), Error);
  EXPECT_THROW(file.at("missing"), Error);
}

TEST(Safetensors, RejectsEveryTruncation) {
  const std::string bytes = sample_file();
  for (size_t n = 0; n < bytes.size(); ++n)
    EXPECT_EQ(parse_error_code(bytes.substr(0, n)), ErrorCode::kParse) << "truncated to " << n;
}

TEST(Safetensors, RejectsHostileHeaders) {
  auto with_header = [](const std::string& json, size_t data_bytes) {
    std::string out(8, '\0');
    uint64_t len = json.size();
    std::memcpy(&out[0], &len, 8);
    return out + json + std::string(data_bytes, '\0');
  };
  EXPECT_EQ(parse_error_code(with_header("not json", 0)), ErrorCode::kParse);
  EXPECT_EQ(parse_error_code(with_header("[1,2]", 0)), ErrorCode::kParse);
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"F32","shape":[2],"data_offsets":[0,16]}})", 8)),
            ErrorCode::kParse);  // range past the end
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", 8)),
            ErrorCode::kParse);  // size does not match the shape
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"Q4","shape":[2],"data_offsets":[0,8]}})", 8)),
            ErrorCode::kParse);  // unknown dtype
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]}})", 8)),
            ErrorCode::kParse);  // negative dimension
  EXPECT_EQ(parse_error_code(with_header(
                R"({"x":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]}})", 8)),
            ErrorCode::kParse);  // absurd size, overflow
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"F32","shape":[2],"data_offsets":[8,0]}})", 8)),
            ErrorCode::kParse);  // reversed range
  EXPECT_EQ(parse_error_code(with_header(R"({"x":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                                         R"("y":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})",
                                         12)),
            ErrorCode::kParse);  // overlapping tensors
  std::string huge(8, '\xff');
  EXPECT_EQ(parse_error_code(huge), ErrorCode::kParse);  // header length beyond the file
}

TEST(Safetensors, WritesAtomicallyAndReadsBack) {
  const std::string dir = test::temp_dir("safetensors");
  const float v[3] = {0.5f, -1.5f, 2.5f};
  write_safetensors(dir + "/t.safetensors", {{"v", DType::kF32, {3}, v}}, {});
  const auto file = SafetensorsFile::open(dir + "/t.safetensors");
  EXPECT_EQ(file.floats("v"), (std::vector<float>{0.5f, -1.5f, 2.5f}));
  EXPECT_THROW(SafetensorsFile::open(dir + "/absent.safetensors"), Error);
  EXPECT_THROW(SafetensorsFile::open(dir), Error);  // a directory
}

TEST(Safetensors, ReadsEveryGoldenFile) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const auto file = SafetensorsFile::open(golden + "/vqvae.safetensors");
  EXPECT_EQ(file.tensors().size(), 251u);
  EXPECT_NO_THROW(file.expect("model.quantize.codebook", DType::kF32, {1024, 128}));
  EXPECT_NO_THROW(file.expect("output.code_idx", DType::kI64, {2, 34}));
}

}  // namespace
}  // namespace c2g2
