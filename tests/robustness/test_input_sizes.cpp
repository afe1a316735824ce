// Absurd sizes are refused before memory is touched: a model reader's
// announced sizes are checked against the files' limits and its buffer grows
// only with the bytes that arrive (a reader claiming 1 GiB used to cost
// 4.25 GB resident before the refusal).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstring>
#include <string>

#include "c2g2/c2g2.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/model_pack_manifest.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

// Peak resident memory of this process so far, in bytes.
int64_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return int64_t(usage.ru_maxrss) * 1024;
}

// A reader that announces `claimed` bytes for one file and delivers
// `delivered` bytes of spaces before reporting the end.
struct LyingReader {
  std::string name;
  int64_t claimed = 0;
  int64_t delivered = 0;

  static int64_t size(const char* file, void* self) {
    const auto* r = static_cast<LyingReader*>(self);
    return file == r->name ? r->claimed : 2;
  }
  static int64_t read(const char* file, uint64_t offset, void* dst, size_t size, void* self) {
    const auto* r = static_cast<LyingReader*>(self);
    const int64_t total = file == r->name ? r->delivered : 2;
    if (static_cast<int64_t>(offset) >= total) return 0;
    const size_t n = std::min<size_t>(size, static_cast<size_t>(total - static_cast<int64_t>(offset)));
    if (file == r->name) std::memset(dst, ' ', n);
    else std::memcpy(dst, "{}" + offset, n);
    return static_cast<int64_t>(n);
  }
  c2g2_model_reader as_reader() {
    c2g2_model_reader reader{};
    reader.struct_size = sizeof reader;
    reader.user_data = this;
    reader.size = &LyingReader::size;
    reader.read = &LyingReader::read;
    return reader;
  }
};

std::string load_error(LyingReader& lying) {
  const c2g2_model_reader reader = lying.as_reader();
  c2g2_model* model = nullptr;
  EXPECT_NE(c2g2_model_load_from_reader(&reader, "pak:hero", &model), C2G2_OK);
  EXPECT_EQ(model, nullptr);
  return c2g2_last_error_message();
}

TEST(ModelReaderSizes, AnnouncedSizesAboveTheLimitsAreRefused) {
  LyingReader manifest{"manifest.json", int64_t(17) << 20, 0};
  std::string message = load_error(manifest);
  EXPECT_NE(message.find("pak:hero: the reader announces 17825792 bytes of manifest.json, more than the limit"),
            std::string::npos) << message;
  LyingReader weights{"weights.safetensors", int64_t(9) << 30, 0};
  message = load_error(weights);
  EXPECT_NE(message.find("of weights.safetensors, more than the limit"), std::string::npos) << message;
}

TEST(ModelReaderSizes, AClaimOfAGigabyteThatDeliversNothingCostsNothing) {
  const int64_t before = peak_resident_bytes();
  LyingReader weights{"weights.safetensors", int64_t(1) << 30, 100};
  const std::string message = load_error(weights);
  EXPECT_NE(message.find("returned 0 bytes of weights.safetensors at byte 100"), std::string::npos) << message;
  EXPECT_LT(peak_resident_bytes() - before, int64_t(64) << 20) << "bytes of peak resident growth";
}

// An 8 MB model name used to be accepted, carried into every motion's
// provenance and blamed on the output file when that refused it.
TEST(ManifestSizes, StringFieldsLongerThanTheLimitNameTheField) {
  const std::string path = test::default_model_dir() + "/manifest.json";
  nlohmann::json doc = parse_json_document(read_file(path, ModelPackManifest::kMaxFileBytes), path);
  doc["name"] = std::string(8 << 20, 'x');
  try {
    parse_model_pack_manifest(doc.dump(), "huge.json");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: field 'name' is 8388608 bytes long, more than 4096"),
              std::string::npos) << e.what();
  }
  doc["name"] = std::string(4096, 'x');
  EXPECT_EQ(parse_model_pack_manifest(doc.dump(), "long.json").name.size(), 4096u);
}

}  // namespace
}  // namespace c2g2
