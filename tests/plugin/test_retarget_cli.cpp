// `c2g2 retarget` end to end: a motion file in, character files out.
#include <gtest/gtest.h>

#include <filesystem>

#include "gltf/gltf_character.h"
#include "io/atomic_file.h"
#include "mocap/bvh_reader.h"
#include "motion/motion_io.h"
#include "plugin_test_support.h"
#include "run_command.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

test::CommandRun c2g2(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

TEST(RetargetCli, WritesTheMannequinAnimationWithBvhAndPreview) {
  const std::string dir = test::temp_dir("retarget_cli");
  const std::string motion = dir + "/take.c2m";
  write_motion(motion, test::generated_take());
  const test::CommandRun r = c2g2("retarget --motion " + motion + " --out " + dir + "/take.glb --ted-bvh " + dir +
                                  "/ted.bvh --preview " + dir + "/take.png --preview-frames 0,10,20");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("matched 52 bones"), std::string::npos) << r.output;
  EXPECT_EQ(read_gltf_character(dir + "/take.glb").clips.size(), 1u);
  EXPECT_EQ(read_bvh(dir + "/ted.bvh").frames, test::generated_take().frames);
  EXPECT_GT(fs::file_size(dir + "/take.png"), 1000u);
}

TEST(RetargetCli, WritesTheDetectionReportThatItsSchemaDescribes) {
  const std::string dir = test::temp_dir("retarget_cli_report");
  const std::string motion = dir + "/take.c2m";
  write_motion(motion, test::generated_take());
  const test::CommandRun r = c2g2("retarget --motion " + motion + " --quiet --out " + dir + "/take.bvh --report " + dir + "/report.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json report = nlohmann::json::parse(read_file(dir + "/report.json", 1 << 20));
  EXPECT_EQ(test::schema_errors("retarget_report.schema.json", report), std::vector<std::string>{});
  EXPECT_EQ(test::schema_errors("retarget_detection.schema.json", report["detection"]), std::vector<std::string>{});
  EXPECT_EQ(report["map_from"], "detected");
  EXPECT_GT(report["detection"]["confidence"].get<double>(), 0.9);
  const test::CommandRun bad = c2g2("retarget --motion " + motion + " --out " + dir + "/x.glb --report " + dir + "/report.txt");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("the report must end in .json"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir + "/x.glb"));
}

// The mannequin's proportions match the generated skeleton's: auto copies
// directions, on fits the hands, off leaves the report's entry out.
TEST(RetargetCli, ProportionsSwitchTheHandFitAndReportIt) {
  const std::string dir = test::temp_dir("retarget_cli_proportions");
  const std::string motion = dir + "/take.c2m";
  write_motion(motion, test::generated_take());
  auto report_for = [&](const std::string& option) {
    const test::CommandRun r = c2g2("retarget --motion " + motion + " " + option + " --out " + dir + "/take.bvh --report " +
                                    dir + "/report.json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json report = nlohmann::json::parse(read_file(dir + "/report.json", 1 << 20));
    EXPECT_EQ(test::schema_errors("retarget_report.schema.json", report), std::vector<std::string>{}) << option;
    return std::make_pair(r.output, report);
  };
  const auto [auto_text, automatic] = report_for("");
  EXPECT_EQ(automatic["proportions"]["mode"], "auto");
  EXPECT_EQ(automatic["proportions"]["applied"], false);
  EXPECT_NE(auto_text.find("directions copied"), std::string::npos) << auto_text;
  const auto [on_text, on] = report_for("--proportions on");
  EXPECT_EQ(on["proportions"]["applied"], true);
  EXPECT_EQ(on["proportions"]["frames"], test::generated_take().frames);
  EXPECT_GT(on["proportions"]["max_shift"].get<double>(), 0.0);
  EXPECT_NE(on_text.find("hands placed"), std::string::npos) << on_text;
  EXPECT_FALSE(report_for("--proportions off").second.contains("proportions"));
  const test::CommandRun bad = c2g2("retarget --motion " + motion + " --proportions sometimes --out " + dir + "/x.glb");
  EXPECT_NE(bad.exit_code, 0);  // the command line's own check
  EXPECT_NE(bad.output.find("--proportions"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir + "/x.glb"));
}

TEST(RetargetCli, PutsTheMotionOnAThirdPartyMixamoCharacterAsBvh) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string dir = test::temp_dir("retarget_cli_assets");
  const std::string motion = dir + "/take.json";
  write_motion(motion, test::generated_take());
  const test::CommandRun r = c2g2("retarget --motion " + motion + " --character " + assets +
                                  "/characters/mixamo_michelle/Michelle.glb --preset mixamo --mask upper --quiet --out " + dir +
                                  "/michelle.bvh");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_EQ(read_bvh(dir + "/michelle.bvh").joints[0].name, "mixamorig:Hips");
}

TEST(RetargetCli, ErrorsNameTheProblemAndExitWith1) {
  const std::string dir = test::temp_dir("retarget_cli_errors");
  const std::string motion = dir + "/take.json";
  write_motion(motion, test::generated_take());
  test::CommandRun r = c2g2("retarget --motion " + motion + " --preset nope --out " + dir + "/x.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("c2g2: error: unknown retarget preset 'nope'"), std::string::npos) << r.output;
  r = c2g2("retarget --motion " + dir + "/absent.json --out " + dir + "/x.glb");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("absent.json"), std::string::npos) << r.output;
  r = c2g2("retarget --motion " + motion + " --out " + dir + "/x.glb --preview-frames 1,x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--preview-frames expects frame numbers"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/x.glb"));
}

}  // namespace
}  // namespace c2g2
