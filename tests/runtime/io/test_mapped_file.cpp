// Files read in place: the bytes as written, the same refusals as a whole-file
// read (missing, a directory, a device, over the limit, each naming the path),
// and a safetensors file read from the mapping, truncated files refused.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.h"
#include "io/mapped_file.h"
#include "io/safetensors.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

ErrorCode map_error(const std::string& path, uint64_t limit, const std::string& expect_in_message) {
  try {
    map_file(path, limit);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(expect_in_message), std::string::npos) << e.what();
    return e.code();
  }
  ADD_FAILURE() << path << " was mapped";
  return ErrorCode::kInternal;
}

TEST(MappedFile, GivesTheFilesBytesInPlace) {
  const std::string dir = test::temp_dir("mapped_file");
  std::string bytes(100000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7 + 3);
  write(dir + "/f.bin", bytes);
  const auto mapped = map_file(dir + "/f.bin", bytes.size());
  ASSERT_EQ(mapped->size(), bytes.size());
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(mapped->data()), mapped->size()), bytes);
  // The mapping outlives the file's name.
  std::remove((dir + "/f.bin").c_str());
  EXPECT_EQ(static_cast<char>(mapped->data()[99999]), bytes[99999]);
  write(dir + "/empty.bin", "");
  EXPECT_EQ(map_file(dir + "/empty.bin", 10)->size(), 0u);
}

TEST(MappedFile, RefusesWhatAWholeFileReadRefuses) {
  const std::string dir = test::temp_dir("mapped_file_refusals");
  EXPECT_EQ(map_error(dir + "/absent.bin", 100, "cannot open"), ErrorCode::kIo);
  EXPECT_EQ(map_error(dir, 100, "is a directory"), ErrorCode::kIo);
  EXPECT_EQ(map_error("/dev/zero", 100, "device or special file"), ErrorCode::kIo);
  write(dir + "/big.bin", std::string(101, 'x'));
  EXPECT_EQ(map_error(dir + "/big.bin", 100, "more than the limit of 100"), ErrorCode::kInvalidArgument);
}

TEST(MappedFile, SafetensorsAreReadFromTheMappingAndTruncationsRefused) {
  const std::string dir = test::temp_dir("mapped_safetensors");
  const float v[4] = {0.5f, -1.5f, 2.5f, 8.0f};
  const std::string bytes = encode_safetensors({{"v", DType::kF32, {4}, v}}, {});
  write(dir + "/t.safetensors", bytes);
  EXPECT_EQ(SafetensorsFile::open(dir + "/t.safetensors").floats("v"), (std::vector<float>{0.5f, -1.5f, 2.5f, 8.0f}));
  for (const size_t n : {size_t(0), size_t(5), size_t(8), bytes.size() / 2, bytes.size() - 1}) {
    write(dir + "/cut.safetensors", bytes.substr(0, n));
    try {
      SafetensorsFile::open(dir + "/cut.safetensors");
      ADD_FAILURE() << "a file cut to " << n << " bytes was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kParse) << e.what();
      EXPECT_NE(std::string(e.what()).find("cut.safetensors"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace c2g2
