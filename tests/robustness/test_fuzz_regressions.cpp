// Inputs the fuzz harnesses (fuzz/, docs/fuzzing.md) found, minimised: each
// once escaped its reader as something other than a c2g2::Error (or worse).
// Each test feeds the bytes to the same entry point its harness drives and
// asserts the reader's refusal names the input and the problem.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "gltf/gltf_document.h"
#include "io/json_document.h"
#include "motion/speaker_profile.h"

namespace c2g2 {
namespace {

// Runs `read` and returns the c2g2::Error's message; fails the test when the
// input is accepted.
template <class Read>
std::string refusal(Read&& read, ErrorCode code = ErrorCode::kParse) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

// fuzz_clip_dataset_index: a number beyond double's range is not a
// json::parse_error but a json::out_of_range, which once escaped the index
// reader's catch.
TEST(FuzzRegressions, ClipDatasetIndexWithANumberTooLargeForADouble) {
  const std::string message = refusal([] {
    parse_clip_dataset_index(parse_json_document(R"({"format": 1.1e3080})", "dataset.json"), "dataset.json");
  });
  EXPECT_NE(message.find("dataset.json: not valid JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("number overflow"), std::string::npos) << message;
}

// fuzz_gltf_character: a .gltf buffer (or image) whose uri is not a string
// escaped as nlohmann's type_error.
TEST(FuzzRegressions, GltfWithAUriThatIsNotAString) {
  std::string message = refusal([] { decode_gltf_text(R"({"buffers": [{"uri": 5}]})", "/nonexistent/c.gltf"); });
  EXPECT_NE(message.find("/nonexistent/c.gltf: buffers[0] has no uri string"), std::string::npos) << message;
  message = refusal([] { decode_gltf_text(R"({"images": [{"uri": []}]})", "/nonexistent/c.gltf"); });
  EXPECT_NE(message.find("/nonexistent/c.gltf: an image's uri is not a string"), std::string::npos) << message;
}

// fuzz_speaker_profile (10-minute run): a "format" that is a number made the
// format check's json::value throw type_error past the reader.
TEST(FuzzRegressions, SpeakerProfileWhoseFormatIsANumber) {
  const std::string message =
      refusal([] { decode_speaker_profile("{\n \"format\": 4444444444444444444444444444}", "speaker.json"); });
  EXPECT_NE(message.find("speaker.json: not a speaker profile"), std::string::npos) << message;
}

}  // namespace
}  // namespace c2g2
