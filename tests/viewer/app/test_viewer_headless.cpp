// c2g2-viewer --headless --script: a scripted in-betweening session whose
// exported glTF changes only inside the interval and its blend frames, a
// screenshot of the whole UI (compared with a golden on the JFK recording of
// ../shared/assets), sessions saved and reloaded, and scripts with mistakes
// refused with the action named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "golden_image.h"
#include "render/png_file.h"
#include "viewer_app_test_support.h"

namespace c2g2::viewer {
namespace {

using nlohmann::json;
using testing::asset;
using testing::fresh_dir;

std::string write_script(const std::string& dir, const json& actions) {
  const std::string path = dir + "/script.json";
  std::ofstream(path) << json{{"format", "c2g2-viewer-script"}, {"format_version", 1}, {"actions", actions}}.dump(2);
  return path;
}

int run_viewer(const std::string& script, const std::string& out, std::string& output) {
  return testing::run_command(std::string("\"") + C2G2_VIEWER_EXE + "\" --headless --threads 1 --model \"" +
                                  testing::default_model_dir() + "\" --script \"" + script + "\" --out \"" + out + "\"",
                              output);
}

bool frame_equal(const testing::ExportedChannel& a, const testing::ExportedChannel& b, int64_t frame) {
  for (int k = 0; k < a.components; ++k)
    if (a.values[size_t(frame * a.components + k)] != b.values[size_t(frame * b.components + k)]) return false;
  return true;
}

// A scripted session on `speech`: generate, select [45, 75), in-between it
// with another seed and guidance, screenshot the side-by-side layout, export
// both takes, save and reload the session, export again. Checks the exports
// and the session file; returns the screenshot's path ("" on failure).
std::string run_inbetween_session(const std::string& speech, const std::string& dir) {
  const int64_t begin = 45, end = 75;
  const std::string script = write_script(dir, json::array({
      {{"action", "open_audio"}, {"path", speech}},
      {{"action", "settings"}, {"sampler", "ddim"}, {"steps", 5}, {"seed", 1}},
      {{"action", "generate"}},
      {{"action", "select"}, {"begin", begin}, {"end", end}},
      {{"action", "settings"}, {"seed", 2}, {"guidance", 2.5}},
      {{"action", "inbetween"}},
      {{"action", "playhead"}, {"frame", 60}},
      {{"action", "layout"}, {"layout", "side_by_side"}},
      {{"action", "screenshot"}, {"path", "inbetween.png"}, {"width", 960}, {"height", 600}},
      {{"action", "export"}, {"take", "Take 1"}, {"path", "take1.glb"}},
      {{"action", "export"}, {"path", "take2.glb"}},
      {{"action", "save_session"}, {"path", "session.json"}},
      {{"action", "load_session"}, {"path", dir + "/session.json"}},
      {{"action", "export"}, {"path", "take2_reloaded.glb"}},
  }));
  std::string output;
  const int code = run_viewer(script, dir, output);
  EXPECT_EQ(code, 0) << output;
  if (code != 0) return "";

  const auto before = testing::read_exported_animation(dir + "/take1.glb", "Take 1");
  const auto after = testing::read_exported_animation(dir + "/take2.glb", "Take 1 in-between 1");
  EXPECT_EQ(before.frames, after.frames);
  EXPECT_EQ(before.channels.size(), after.channels.size());
  EXPECT_GT(before.frames, end + 10);
  if (before.frames != after.frames || before.channels.size() != after.channels.size()) return "";
  for (int64_t f = 0; f < before.frames; ++f) {
    bool same = true;
    for (size_t c = 0; c < before.channels.size(); ++c) same = same && frame_equal(before.channels[c], after.channels[c], f);
    if (f < begin - 4 || f >= end + 4) EXPECT_TRUE(same) << "frame " << f << " outside the interval changed";
    if (f >= begin && f < end) EXPECT_FALSE(same) << "frame " << f << " inside the interval was not regenerated";
  }

  // The in-between keeps the guidance scale it was made with; the first take the model's own.
  std::ifstream session_file(dir + "/session.json");
  const json session = json::parse(session_file);
  EXPECT_TRUE(session["takes"][0]["settings"]["guidance_scale"].is_null()) << session.dump();
  EXPECT_EQ(session["takes"][1]["settings"]["guidance_scale"], 2.5) << session.dump();

  // The reloaded session exports the same take.
  std::ifstream a(dir + "/take2.glb", std::ios::binary), b(dir + "/take2_reloaded.glb", std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
  return dir + "/inbetween.png";
}

TEST(ViewerHeadless, AScriptedInbetweenChangesOnlyTheIntervalOfTheExportedGltf) {
  const std::string dir = fresh_dir("headless_inbetween");
  const std::string shot = run_inbetween_session(testing::speech_like_wav(dir, 5.0), dir);
  ASSERT_FALSE(shot.empty());
  // The whole UI, headless: a drawn frame of the requested size, not a cleared buffer.
  const RgbaImage image = read_png_file(shot);
  EXPECT_EQ(image.width, 960);
  EXPECT_EQ(image.height, 600);
  std::set<uint32_t> colours;
  for (size_t i = 0; i < image.pixel_count(); i += 7) {
    const uint8_t* p = image.pixels.data() + i * 4;
    colours.insert(uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2]);
  }
  EXPECT_GT(colours.size(), 50u) << "the screenshot looks blank";
}

// The same session on the JFK recording of ../shared/assets, whose UI
// screenshot (menus, panels, the character with the stick figure beside it,
// the timeline with both takes and the recording's waveform) is compared
// with a golden image.
TEST(ViewerHeadless, AScriptedInbetweenOnAThirdPartyRecordingDrawsTheGoldenUi) {
  const std::string speech = asset("speech/jfk/jfk.wav");
  if (speech.empty()) GTEST_SKIP() << "needs ../shared/assets";
  const std::string dir = fresh_dir("headless_inbetween_jfk");
  const std::string shot = run_inbetween_session(speech, dir);
  ASSERT_FALSE(shot.empty());
  const auto result = testing::check_golden(read_png_file(shot),
                                            std::string(C2G2_TEST_SOURCE_DIR) + "/tests/viewer/app/golden/inbetween_ui.png",
                                            testing::GoldenTolerance{32, 0.02}, dir, "inbetween_ui");
  EXPECT_TRUE(result.passed()) << result.message;
}

TEST(ViewerHeadless, ScriptMistakesNameTheActionAndWriteNothing) {
  const std::string dir = fresh_dir("headless_mistakes");
  std::string output;
  std::string script = write_script(dir, json::array({{{"action", "playhead"}, {"frame", 0}}, {{"action", "fly"}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[1]: unknown action 'fly'"), std::string::npos) << output;

  script = write_script(dir, json::array({{{"action", "open_audio"}, {"path", "/nonexistent/speech.wav"}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[0] (open_audio)"), std::string::npos) << output;
  EXPECT_NE(output.find("/nonexistent/speech.wav"), std::string::npos) << output;

  script = write_script(dir, json::array({{{"action", "generate"}, {"seed", 3}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("unknown field 'seed'"), std::string::npos) << output;

  script = write_script(dir, json::array({{{"action", "settings"}, {"guidance", -1}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("guidance must be"), std::string::npos) << output;

  script = write_script(dir, json::array({{{"action", "export"}, {"path", "never.glb"}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("no take"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/never.glb"));

  // A mistake the format alone shows stops the script before its first action.
  script = write_script(dir, json::array({{{"action", "screenshot"}, {"path", "first.png"}},
                                          {{"action", "select"}, {"begin", "two"}, {"end", 9}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[1] (select): begin must be an integer"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/first.png"));

  std::ofstream(dir + "/truncated.json") << "{\"format\": \"c2g2-viewer-script\", \"actions\": [";
  EXPECT_EQ(run_viewer(dir + "/truncated.json", dir + "/out", output), 1);
  EXPECT_NE(output.find("truncated.json: not valid JSON"), std::string::npos) << output;

  std::ofstream(dir + "/numeric_format.json") << "{\"format\": 18446744073709551617, \"actions\": []}";
  EXPECT_EQ(run_viewer(dir + "/numeric_format.json", dir + "/out", output), 1);
  EXPECT_NE(output.find("numeric_format.json: not a viewer script"), std::string::npos) << output;

  std::ofstream(dir + "/deep.json") << "{\"format\": \"c2g2-viewer-script\", \"actions\": "
                                    << std::string(100000, '[') << std::string(100000, ']') << "}";
  EXPECT_EQ(run_viewer(dir + "/deep.json", dir + "/out", output), 1);
  EXPECT_NE(output.find("deep.json: JSON nests deeper than 64 levels"), std::string::npos) << output;
}

}  // namespace
}  // namespace c2g2::viewer
