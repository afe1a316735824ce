#include <gtest/gtest.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "motion/motion_io.h"
#include "motion/speaker_profile.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

SpeakerProfile sample() {
  SpeakerProfile p;
  p.name = "tall speaker";
  for (int b = 0; b < 42; ++b) p.bone_vectors.insert(p.bone_vectors.end(), {0.01f * b, -0.2f, 0.05f});
  return p;
}

TEST(SpeakerProfile, RoundTripsAndMatchesTheSchema) {
  const SpeakerProfile p = sample();
  const std::string text = encode_speaker_profile(p);
  EXPECT_EQ(test::joined(test::schema_errors("speaker.schema.json", nlohmann::json::parse(text))), "");
  const SpeakerProfile back = decode_speaker_profile(text, "p.json");
  EXPECT_EQ(back.name, p.name);
  EXPECT_EQ(back.bone_vectors, p.bone_vectors);
  EXPECT_EQ(back.skeleton, SkeletonKind::kTedExpressive);
}

TEST(SpeakerProfile, RejectsUnusableProfiles) {
  auto doc = nlohmann::json::parse(encode_speaker_profile(sample()));
  auto expect_bad = [](const nlohmann::json& d, const std::string& needle) {
    try {
      decode_speaker_profile(d.dump(), "speaker.json");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("speaker.json"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto bad = doc;
  bad["bone_vectors"].erase(0);
  expect_bad(bad, "42 bone vectors");
  EXPECT_FALSE(test::schema_errors("speaker.schema.json", bad).empty());
  bad = doc;
  bad["bone_vectors"][5] = {0, 0, 0};
  expect_bad(bad, "zero length");
  bad = doc;
  bad["bone_vectors"][1] = {1, "x", 2};
  expect_bad(bad, "bone_vectors[1]");
  bad = doc;
  bad["skeleton"] = "smplx";
  expect_bad(bad, "unknown skeleton");
  bad = doc;
  bad["format"] = "c2g2-motion";
  expect_bad(bad, "not a speaker profile");
  bad["format"] = nullptr;  // once an internal type error
  expect_bad(bad, "not a speaker profile");
  EXPECT_THROW(decode_speaker_profile("{", "speaker.json"), Error);
}

TEST(SpeakerProfile, ReferenceFromProfileOrRealLengthMotion) {
  const std::string dir = test::temp_dir("speaker");
  write_speaker_profile(dir + "/s.json", sample());
  EXPECT_EQ(read_speaker_reference(dir + "/s.json", 0).bone_vectors, sample().bone_vectors);
  EXPECT_THROW(read_speaker_reference(dir + "/s.json", 1), Error);

  Motion m;
  m.representation = DirRepresentation::kRealLength;
  m.frames = 2;
  m.dirs = sample().bone_vectors;
  for (float v : sample().bone_vectors) m.dirs.push_back(2 * v);
  write_motion(dir + "/m.c2m", m);
  write_motion(dir + "/m.json", m);
  EXPECT_EQ(read_speaker_reference(dir + "/m.c2m", 1).bone_vectors,
            std::vector<float>(m.dirs.begin() + 126, m.dirs.end()));
  EXPECT_EQ(read_speaker_reference(dir + "/m.json", 0).bone_vectors, sample().bone_vectors);
  EXPECT_THROW(read_speaker_reference(dir + "/m.json", 2), Error);
  m.representation = DirRepresentation::kUnit;
  write_motion(dir + "/unit.json", m);
  EXPECT_THROW(read_speaker_reference(dir + "/unit.json", 0), Error);
}

}  // namespace
}  // namespace c2g2
