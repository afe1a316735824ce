// c2g2-viewer --headless --script: a scripted in-betweening session whose
// exported glTF changes only inside the interval and its blend frames, a
// screenshot of the whole UI (compared with a golden on the JFK recording of
// ../shared/assets), sessions saved and reloaded, live mode streaming a line
// onto the character and keeping it as a take, the precision a script asks
// for, and scripts with mistakes refused with the action named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "c2g2/c2g2.h"
#include "document_test_support.h"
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

json read_json(const std::string& path) {
  std::ifstream file(path);
  return json::parse(file);
}

// Pixels of `a` and `b` (the same size) inside [x0, x1) × [y0, y1) whose
// colour differs by more than `tolerance` in some channel.
int64_t pixels_differing(const RgbaImage& a, const RgbaImage& b, int x0, int y0, int x1, int y1, int tolerance) {
  int64_t count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = a.pixels.data() + (size_t(y) * size_t(a.width) + size_t(x)) * 4;
      const uint8_t* q = b.pixels.data() + (size_t(y) * size_t(b.width) + size_t(x)) * 4;
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > tolerance) {
          ++count;
          break;
        }
    }
  return count;
}

// Pixels of exactly `rgb` (the timeline's opaque colours are drawn as given).
int64_t pixels_of_colour(const RgbaImage& image, uint8_t r, uint8_t g, uint8_t b) {
  int64_t count = 0;
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    const uint8_t* p = image.pixels.data() + i * 4;
    count += p[0] == r && p[1] == g && p[2] == b;
  }
  return count;
}

// 4 s of speech streamed three times faster than real time, hop 2 with
// 0.5 s of look-ahead: the report, the screenshot halfway through, the take
// it leaves (exported, saved) and the script itself against the schema.
TEST(ViewerHeadless, LiveModeStreamsALineOntoTheCharacterAndKeepsItAsATake) {
  const std::string dir = fresh_dir("headless_live");
  const double seconds = 4.0;
  const json actions = json::array({
      {{"action", "layout"}, {"layout", "character"}},
      {{"action", "open_audio"}, {"path", testing::speech_like_wav(dir, seconds)}},
      {{"action", "screenshot"}, {"path", "rest.png"}, {"width", 960}, {"height", 600}},
      {{"action", "live"}, {"lookahead", 0.5}, {"hop", 2}, {"speed", 3.0}, {"screenshot", "live.png"},
       {"screenshot_at", 2.5}, {"width", 960}, {"height", 600}, {"report", "live.json"}},
      {{"action", "screenshot"}, {"path", "after.png"}, {"width", 960}, {"height", 600}},
      {{"action", "export"}, {"path", "live_take.json"}},
      {{"action", "save_session"}, {"path", "session.json"}},
  });
  const std::string script = write_script(dir, actions);
  EXPECT_EQ(test::schema_errors(C2G2_SCRIPT_SCHEMA, read_json(script)), "");
  std::string output;
  ASSERT_EQ(run_viewer(script, dir, output), 0) << output;

  // The whole line streamed: its frames at 15 fps, the take the document's length.
  const json report = read_json(dir + "/live.json");
  EXPECT_EQ(report["format"], "c2g2-viewer-live-report") << report.dump(2);
  EXPECT_EQ(report["line_frames"], int64_t(std::ceil(seconds * 15))) << report.dump(2);
  EXPECT_EQ(report["frames"], report["line_frames"]) << report.dump(2);
  EXPECT_EQ(report["take"], "Live 1");
  EXPECT_EQ(report["take_frames"], 64);  // 34 + 30: the offline take of 4 s
  // Latencies measured, finite, and at least the setting (the look-ahead)
  // for the frames that waited a whole hop, less the part of a 20 ms chunk
  // their first sample came early with.
  const double setting = report["latency_setting_ms"].get<double>();
  EXPECT_NEAR(setting, 500.0, 1e-6);  // the look-ahead
  for (const char* key : {"now", "p50", "p95", "max"}) {
    ASSERT_TRUE(report["latency_ms"][key].is_number()) << key << ": " << report.dump(2);
    EXPECT_TRUE(std::isfinite(report["latency_ms"][key].get<double>())) << key;
  }
  EXPECT_GE(report["latency_ms"]["p95"].get<double>(), setting - 20.0) << report.dump(2);
  EXPECT_GE(report["latency_ms"]["max"].get<double>(), setting - 20.0) << report.dump(2);
  EXPECT_GT(report["playback_delay_ms"].get<double>(), setting);
  const json& strokes = report["strokes"];
  ASSERT_FALSE(strokes.empty()) << report.dump(2);
  for (size_t i = 0; i < strokes.size(); ++i) {
    EXPECT_GE(strokes[i].get<double>(), 0.0);
    EXPECT_LE(strokes[i].get<double>(), seconds);
    if (i > 0) EXPECT_GE(strokes[i].get<double>(), strokes[i - 1].get<double>());
  }
  EXPECT_FALSE(report["speech_onsets"].empty()) << report.dump(2);

  // Halfway through, the character is posed by the stream, not standing at rest.
  const RgbaImage rest = read_png_file(dir + "/rest.png"), live = read_png_file(dir + "/live.png");
  ASSERT_EQ(live.width, 960);
  ASSERT_EQ(live.height, 600);
  const int64_t moved = pixels_differing(rest, live, 360, 40, 950, 380, 24);
  EXPECT_GT(moved, 500) << "the viewport looks the same as the rest pose";
  // The live lane: stroke markers (drawn opaque, in their own colour) while
  // streaming and after; the band of computed frames.
  EXPECT_GT(pixels_of_colour(live, 80, 230, 255), 0) << "no stroke marker halfway through";
  EXPECT_GT(pixels_of_colour(read_png_file(dir + "/after.png"), 80, 230, 255), 0) << "no stroke marker at the end";

  // A normal take: exported with the document's length, saved in the session.
  const json motion = read_json(dir + "/live_take.json");
  EXPECT_EQ(motion["frames"], 64);
  EXPECT_EQ(motion["representation"], "unit");
  const json session = read_json(dir + "/session.json");
  ASSERT_EQ(session["takes"].size(), 1u) << session.dump();
  EXPECT_EQ(session["takes"][0]["name"], "Live 1");
  EXPECT_EQ(session["takes"][0]["settings"]["sampler"], "ddim");
}

// Each take keeps the precision it asked for (the session file) and records
// what ran (the exported motion's provenance): bf16 only where this machine
// has it.
TEST(ViewerHeadless, AScriptedPrecisionReachesEachRun) {
  const std::string dir = fresh_dir("headless_precision");
  const std::string script = write_script(dir, json::array({
      {{"action", "open_audio"}, {"path", testing::speech_like_wav(dir, 3.0)}},
      {{"action", "settings"}, {"steps", 3}, {"precision", "fp32"}},
      {{"action", "generate"}},
      {{"action", "settings"}, {"precision", "bf16"}},
      {{"action", "generate"}},
      {{"action", "export"}, {"take", "Take 1"}, {"path", "fp32.json"}},
      {{"action", "export"}, {"take", "Take 2"}, {"path", "bf16.json"}},
      {{"action", "save_session"}, {"path", "session.json"}},
  }));
  EXPECT_EQ(test::schema_errors(C2G2_SCRIPT_SCHEMA, read_json(script)), "");
  std::string output;
  ASSERT_EQ(run_viewer(script, dir, output), 0) << output;
  int32_t bf16_runs = C2G2_PRECISION_FP32;
  ASSERT_EQ(c2g2_kernel_precision(C2G2_PRECISION_BF16, &bf16_runs), C2G2_OK);
  EXPECT_EQ(read_json(dir + "/fp32.json")["provenance"]["precision"], "fp32");
  EXPECT_EQ(read_json(dir + "/bf16.json")["provenance"]["precision"],
            bf16_runs == C2G2_PRECISION_BF16 ? "bf16" : "fp32");
  const json session = read_json(dir + "/session.json");
  ASSERT_EQ(session["takes"].size(), 2u) << session.dump();
  EXPECT_EQ(session["takes"][0]["settings"]["precision"], "fp32");
  EXPECT_EQ(session["takes"][1]["settings"]["precision"], "bf16");
}

TEST(ViewerHeadless, LiveScriptMistakesNameTheActionAndTheFile) {
  const std::string dir = fresh_dir("headless_live_mistakes");
  std::string output;
  std::string script = write_script(dir, json::array({{{"action", "live"}, {"path", "/nonexistent/line.wav"}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[0] (live)"), std::string::npos) << output;
  EXPECT_NE(output.find("/nonexistent/line.wav"), std::string::npos) << output;

  std::ofstream(dir + "/not_speech.wav") << "this is text, not a sound file";
  script = write_script(dir, json::array({{{"action", "live"}, {"path", "not_speech.wav"}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("not_speech.wav"), std::string::npos) << output;

  script = write_script(dir, json::array({{{"action", "live"}, {"speed", 4}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("open speech first"), std::string::npos) << output;

  const std::string speech = testing::speech_like_wav(dir, 1.0);
  script = write_script(dir, json::array({{{"action", "live"}, {"path", speech}, {"steps", 1000000}}}));
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[0] (live): live mode"), std::string::npos) << output;

  // What the format alone rules out stops the script before it starts, and the schema says so too.
  for (const json& bad : {json{{"action", "live"}, {"speed", 0.5}}, json{{"action", "live"}, {"hop", "two"}},
                          json{{"action", "live"}, {"lookahead", -1}}, json{{"action", "live"}, {"loud", true}}}) {
    script = write_script(dir, json::array({{{"action", "screenshot"}, {"path", "first.png"}}, bad}));
    EXPECT_NE(test::schema_errors(C2G2_SCRIPT_SCHEMA, read_json(script)), "") << bad.dump();
    EXPECT_EQ(run_viewer(script, dir + "/out", output), 1) << bad.dump();
    EXPECT_NE(output.find("actions[1] (live)"), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/first.png"));
  }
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

  // An unknown precision, which the schema refuses too, stops the script before its first action.
  script = write_script(dir, json::array({{{"action", "screenshot"}, {"path", "first.png"}},
                                          {{"action", "settings"}, {"precision", "fp16"}}}));
  EXPECT_NE(test::schema_errors(C2G2_SCRIPT_SCHEMA, read_json(script)), "");
  EXPECT_EQ(run_viewer(script, dir + "/out", output), 1);
  EXPECT_NE(output.find("actions[1] (settings): precision must be 'default', 'fp32' or 'bf16', got 'fp16'"),
            std::string::npos)
      << output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/first.png"));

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
