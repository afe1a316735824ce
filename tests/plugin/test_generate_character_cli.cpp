// `c2g2 generate ... --out FILE.glb`: speech straight onto a character, on a
// pack built from the golden weights (the README's main command).
#include <gtest/gtest.h>

#include <filesystem>

#include "gltf/gltf_character.h"
#include "golden_pack.h"
#include "run_command.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

class GenerateCharacter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string golden = test::golden_dir(), assets = test::assets_dir();
    if (golden.empty() || assets.empty()) return;
    pack_ = new std::string(test::write_golden_pack(golden));
    assets_ = new std::string(assets);
    work_ = new std::string(test::temp_dir("generate_character"));
  }
  void SetUp() override {
    if (!pack_) GTEST_SKIP() << "needs ../shared/golden and ../shared/assets";
  }
  static test::CommandRun generate(const std::string& args) {
    return test::run_command(std::string(C2G2_CLI_PATH) + " generate --model " + *pack_ + " --audio " + *assets_ +
                             "/speech/jfk/jfk.wav --sampler ddim --steps 4 --quiet " + args);
  }
  static std::string* pack_;
  static std::string* assets_;
  static std::string* work_;
};
std::string* GenerateCharacter::pack_ = nullptr;
std::string* GenerateCharacter::assets_ = nullptr;
std::string* GenerateCharacter::work_ = nullptr;

TEST_F(GenerateCharacter, WritesTheAnimatedMannequinAndAPreview) {
  const std::string out = *work_ + "/take.glb", png = *work_ + "/take.png";
  const test::CommandRun r = generate("--out " + out + " --preview " + png);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const GltfCharacter back = read_gltf_character(out);
  ASSERT_EQ(back.clips.size(), 1u);
  EXPECT_GT(back.clips[0].duration, 5.0);  // the JFK clip is 11 s
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST_F(GenerateCharacter, AnimatesAUsersCharacter) {
  const std::string out = *work_ + "/michelle.gltf";
  const test::CommandRun r = generate("--character " + *assets_ + "/characters/mixamo_michelle/Michelle.glb --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_gltf_character(out).clips.size(), 3u);  // its SambaDance and TPose, and ours
}

TEST_F(GenerateCharacter, CharacterProblemsFailBeforeSampling) {
  test::CommandRun r = generate("--character " + *work_ + "/absent.glb --out " + *work_ + "/x.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("absent.glb"), std::string::npos) << r.output;
  r = generate("--character " + *assets_ + "/characters/rpm_brunette/brunette-t.glb --out " + *work_ + "/x.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--character and --preview need a .glb, .gltf or .bvh --out"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(*work_ + "/x.glb"));
}

}  // namespace
}  // namespace c2g2
