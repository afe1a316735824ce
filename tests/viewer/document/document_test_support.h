// Shared helpers of the document tests (and of the app tests' schema checks):
// motions made in code, a scratch folder per test, a short speech clip cut
// from a real recording, and JSON Schema validation.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "document/document.h"

namespace c2g2::viewer::test {

constexpr const char* kSkeleton = "ted_expressive";
constexpr int32_t kPoseDim = 126;  // ted_expressive: 42 bones × 3

// `frames` frames of per-bone unit vectors drawn from `seed`.
MotionHandle make_motion(int64_t frames, uint32_t seed, int32_t representation = C2G2_REPRESENTATION_UNIT);
// The unit pose of bone directions drawn from `seed`.
Pose make_pose(uint32_t seed);

// A take of `frames` frames, not yet numbered (id kNoTake).
Take make_take(const std::string& name, int64_t frames, uint32_t seed);

// A document with speech, model and take shape `frames` × kPoseDim set.
Document document_with_shape(int64_t frames, const std::string& folder = "/data");

// A document using every feature a session file stores, with its paths under
// `folder`: two takes of kSessionFrames frames (the first with real-length
// output, the second an in-between of it asking for bf16), pins at frames 3
// and 20, a comparison take and a motion-frame speaker.
constexpr int64_t kSessionFrames = 40;
Document full_document(const std::string& folder);

// The suites on the real default model (models/default of the source tree):
// loaded once per suite; each test skips when it is missing. A subclass's
// SetUp calls this one first and returns when IsSkipped().
class DefaultModelTest : public ::testing::Test {
 protected:
  static const std::string& model_dir();
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  static ModelHandle model_;
};

// A fresh empty folder under the test binary folder, removed on destruction.
class ScratchFolder {
 public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::string read_text(const std::string& path);
// Every way the JSON Schema at `schema_path` finds `document` wrong, one line
// each ("" when valid).
std::string schema_errors(const std::string& schema_path, const nlohmann::json& document);
void write_text(const std::string& path, const std::string& text);

// Writes the first `seconds` of the PCM WAV `source` to `target` as a WAV
// file of the same format. Throws when `source` is not a PCM WAV.
void write_wav_prefix(const std::string& source, const std::string& target, double seconds);

}  // namespace c2g2::viewer::test
