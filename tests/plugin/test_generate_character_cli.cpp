// `c2g2 generate ... --out FILE.glb`: speech straight onto a character (the
// README's main command), on the shipped model pack with speech spoken by
// espeak-ng. The built-in mannequin, also as a user's file, needs nothing
// from ../shared; one test animates a third-party character from
// ../shared/assets.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "gltf/gltf_character.h"
#include "gltf/gltf_document.h"
#include "mannequin/mannequin.h"
#include "io/atomic_file.h"
#include "run_command.h"
#include "schema_validation.h"
#include "spoken_speech.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

class GenerateCharacter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    audio_ = new std::string(test::spoken_wav(test::kShortSentence));
    work_ = new std::string(test::temp_dir("generate_character"));
  }
  static test::CommandRun generate(const std::string& args) {
    return test::run_command(std::string(C2G2_CLI_PATH) + " generate --model " + test::default_model_dir() +
                             " --audio " + *audio_ + " --sampler ddim --steps 4 --quiet " + args);
  }
  static std::string* audio_;
  static std::string* work_;
};
std::string* GenerateCharacter::audio_ = nullptr;
std::string* GenerateCharacter::work_ = nullptr;

TEST_F(GenerateCharacter, WritesTheAnimatedMannequinAndAPreview) {
  const std::string out = *work_ + "/take.glb", png = *work_ + "/take.png";
  const test::CommandRun r = generate("--out " + out + " --preview " + png);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const GltfCharacter back = read_gltf_character(out);
  ASSERT_EQ(back.clips.size(), 1u);
  // The whole take, which covers the speech.
  const int64_t samples = load_speech(*audio_).waveform.size();
  EXPECT_NEAR(back.clips[0].duration, double(take_frame_count(window_count(samples)) - 1) / 15.0, 1e-3);
  EXPECT_GE(back.clips[0].duration, double(samples) / 16000.0 - 1.0 / 15.0);
  EXPECT_GT(fs::file_size(png), 1000u);
  // The take's gesture strokes and the speech's onsets travel with the
  // animation, by time, as markers in its extras.
  const GltfDocument doc = read_gltf_document(out);
  const auto& markers = doc.json["animations"][0]["extras"]["c2g2_markers"];
  ASSERT_TRUE(markers.is_array()) << doc.json["animations"][0].dump();
  double previous = -1;
  std::set<std::string> kinds;
  for (const auto& marker : markers) {
    kinds.insert(marker["kind"].get<std::string>());
    EXPECT_GE(marker["time"].get<double>(), previous);
    previous = marker["time"].get<double>();
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"speech_onset", "stroke"}));
  EXPECT_LE(previous, back.clips[0].duration);
}

// The detection report beside the animated character, as c2g2 retarget writes it.
TEST_F(GenerateCharacter, WritesHowTheMapWasFoundWhenAsked) {
  const std::string out = *work_ + "/reported.glb", report_path = *work_ + "/reported_map.json";
  const test::CommandRun r = generate("--out " + out + " --report " + report_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json report = nlohmann::json::parse(read_file(report_path, 1 << 22));
  EXPECT_EQ(test::schema_errors("retarget_report.schema.json", report), std::vector<std::string>{});
  EXPECT_TRUE(fs::exists(out));
}

// A user's .glb that already has a clip: the mannequin animated once, then
// animated again as a user's character, keeps its clip and gains ours.
TEST_F(GenerateCharacter, AnimatesAUsersCharacterAndKeepsItsClips) {
  const std::string first = *work_ + "/user.glb", out = *work_ + "/user_animated.gltf";
  test::CommandRun r = generate("--out " + first);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = generate("--seed 2 --character " + first + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const GltfCharacter back = read_gltf_character(out);
  ASSERT_EQ(back.clips.size(), 2u);  // the one it had, and ours
  EXPECT_EQ(back.skeleton.joint_count(), read_gltf_character(first).skeleton.joint_count());
}

TEST_F(GenerateCharacter, AnimatesAThirdPartyCharacter) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string out = *work_ + "/michelle.gltf";
  const test::CommandRun r = generate("--character " + assets + "/characters/mixamo_michelle/Michelle.glb --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_gltf_character(out).clips.size(), 3u);  // its SambaDance and TPose, and ours
}

// The model's takes of the two speech files in ../shared on the mannequin and
// the three characters: the hands stay out of the torso and head on 95% of
// the frames and never go more than 1 cm in (docs/retargeting.md).
TEST_F(GenerateCharacter, TheModelsTakesKeepTheHandsOutOfTheBody) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::vector<std::string> characters = {"", assets + "/characters/mixamo_michelle/Michelle.glb",
                                               assets + "/characters/rpm_brunette/brunette-t.glb",
                                               assets + "/characters/quaternius_superhero_male/Superhero_Male_FullBody.gltf"};
  int64_t overlapping_before = 0;
  for (const char* speech : {"jfk/jfk.wav", "ljspeech_LJ001-0001/LJ001-0001.wav"})
    for (const std::string& character : characters) {
      const std::string report = *work_ + "/body.json";
      const test::CommandRun r = test::run_command(
          std::string(C2G2_CLI_PATH) + " generate --model " + test::default_model_dir() + " --audio " + assets +
          "/speech/" + speech + " --sampler ddim --steps 10 --quiet --out " + *work_ + "/body.glb --report " + report +
          (character.empty() ? "" : " --character " + character));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const nlohmann::json json = nlohmann::json::parse(read_file(report, 1 << 22));
      EXPECT_EQ(test::schema_errors("retarget_report.schema.json", json), std::vector<std::string>{});
      const nlohmann::json& body = json.at("body_correction");
      const std::string what = std::string(speech) + " on " + (character.empty() ? "the mannequin" : character);
      EXPECT_LE(body.at("frames_overlapping_after").get<int64_t>(), body.at("frames").get<int64_t>() / 20) << what;
      EXPECT_LE(body.at("deepest_overlap_after").get<double>(), 0.01) << what;
      overlapping_before += body.at("frames_overlapping_before").get<int64_t>();
    }
  EXPECT_GT(overlapping_before, 0);  // the takes did reach into the body
}

TEST_F(GenerateCharacter, CharacterProblemsFailBeforeSampling) {
  test::CommandRun r = generate("--character " + *work_ + "/absent.glb --out " + *work_ + "/x.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("absent.glb"), std::string::npos) << r.output;
  const std::string character = *work_ + "/mannequin.glb";
  write_gltf_document(character, mannequin_document());
  r = generate("--character " + character + " --out " + *work_ + "/x.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--character, --preview and --report need a .glb, .gltf or .bvh --out"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(*work_ + "/x.glb"));
  EXPECT_FALSE(fs::exists(*work_ + "/x.json"));
}

}  // namespace
}  // namespace c2g2
