// The c2g2 command line end to end, on the shipped model pack (models/default)
// with speech spoken by espeak-ng: nothing from ../shared.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "io/atomic_file.h"
#include "io/model_pack_manifest.h"
#include "motion/motion_io.h"
#include "run_command.h"
#include "schema_validation.h"
#include "spoken_speech.h"
#include "test_data.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

// The c2g2 executable with `args`, stdout and stderr together.
test::CommandRun run(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pack_ = new std::string(test::default_model_dir());
    audio_ = new std::string(test::spoken_wav(test::kLongerSentence));
    work_ = new std::string(test::temp_dir("cli"));
  }
  static std::string* pack_;
  static std::string* audio_;
  static std::string* work_;
  std::string fast() const { return "--model " + *pack_ + " --audio " + *audio_ + " --sampler ddim --steps 4 --quiet"; }
};
std::string* Cli::pack_ = nullptr;
std::string* Cli::audio_ = nullptr;
std::string* Cli::work_ = nullptr;

TEST_F(Cli, InfoDescribesThePack) {
  test::CommandRun r = run("info " + *pack_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ModelPackManifest m = read_model_pack_manifest(*pack_);
  EXPECT_NE(r.output.find("ted_expressive"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("name           " + m.name + "\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("codebook " + std::to_string(m.codebook_size) + " x " + std::to_string(m.latent_dim)),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("speaker (SRD)  yes"), std::string::npos) << r.output;
}

TEST_F(Cli, GeneratesATakeCoveringTheSpeech) {
  const std::string out = *work_ + "/take.json";
  test::CommandRun r = run("generate " + fast() + " --seed 3 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << "--quiet printed: " << r.output;
  const Motion m = read_motion(out);
  const int64_t samples = load_speech(*audio_).waveform.size();
  EXPECT_EQ(m.frames, take_frame_count(window_count(samples)));
  EXPECT_GE(m.frames, 94) << "the test speech should span three windows";
  EXPECT_EQ(m.skeleton, SkeletonKind::kTedExpressive);
  EXPECT_EQ(m.representation, DirRepresentation::kUnit);
  EXPECT_EQ(m.provenance.at("sampler"), "ddim");
  EXPECT_EQ(m.provenance.at("seed"), "3");
}

TEST_F(Cli, SameSeedSameMotionOtherSeedOtherMotion) {
  const std::string a = *work_ + "/a.c2m", b = *work_ + "/b.c2m", c = *work_ + "/c.c2m";
  ASSERT_EQ(run("generate " + fast() + " --seed 5 --out " + a).exit_code, 0);
  ASSERT_EQ(run("generate " + fast() + " --seed 5 --out " + b).exit_code, 0);
  ASSERT_EQ(run("generate " + fast() + " --seed 6 --out " + c).exit_code, 0);
  EXPECT_EQ(read_motion(a).dirs, read_motion(b).dirs);
  EXPECT_NE(read_motion(a).dirs, read_motion(c).dirs);
}

TEST_F(Cli, RealLengthOutputFromAReferenceFrame) {
  Motion ref;
  ref.representation = DirRepresentation::kRealLength;
  ref.frames = 1;
  ref.dirs = test::speaker_reference_frame();
  const std::string ref_path = *work_ + "/speaker.json", out = *work_ + "/real.json";
  write_motion(ref_path, ref);
  test::CommandRun r = run("generate " + fast() + " --real-length --reference " + ref_path + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_motion(out).representation, DirRepresentation::kRealLength);
  r = run("generate " + fast() + " --real-length --out " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--reference"), std::string::npos) << r.output;
}

TEST_F(Cli, InbetweenChangesOnlyTheIntervalAndItsBlendFrames) {
  const std::string keep = *work_ + "/keep.json", edited = *work_ + "/edited.json";
  ASSERT_EQ(run("generate " + fast() + " --seed 1 --out " + keep).exit_code, 0);
  test::CommandRun r = run("generate " + fast() + " --seed 2 --inbetween 40:70 --keep " + keep + " --out " + edited);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Motion before = read_motion(keep), after = read_motion(edited);
  ASSERT_EQ(before.frames, after.frames);
  const int64_t width = 126;
  for (int64_t f = 0; f < before.frames; ++f) {
    const bool same = std::equal(before.dirs.begin() + f * width, before.dirs.begin() + (f + 1) * width,
                                 after.dirs.begin() + f * width);
    if (f < 36 || f >= 74) EXPECT_TRUE(same) << "frame " << f << " outside the edit changed";
    if (f >= 40 && f < 70) EXPECT_FALSE(same) << "frame " << f << " inside the edit was not regenerated";
  }
}

TEST_F(Cli, PinsMakeTheTakePassThroughAPose) {
  const std::string source = *work_ + "/pin_source.json", pinned = *work_ + "/pinned.json";
  ASSERT_EQ(run("generate " + fast() + " --seed 1 --out " + source).exit_code, 0);
  test::CommandRun r =
      run("generate " + fast() + " --seed 1 --pin 60:" + source + ":5 --pin 25:" + source + " --pin-radius 5 --out " + pinned);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Motion from = read_motion(source), out = read_motion(pinned);
  const int64_t width = 126;
  for (auto [frame, source_frame] : {std::pair<int64_t, int64_t>{60, 5}, {25, 0}})
    for (int64_t i = 0; i < width; ++i)
      EXPECT_NEAR(out.dirs[size_t(frame * width + i)], from.dirs[size_t(source_frame * width + i)], 1e-5f)
          << "frame " << frame;
  EXPECT_TRUE(std::equal(from.dirs.begin(), from.dirs.begin() + 15 * width, out.dirs.begin())) << "frames far from the pins changed";
  r = run("generate " + fast() + " --pin 60-" + source + " --out " + pinned);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("FRAME:FILE"), std::string::npos) << r.output;
  r = run("generate " + fast() + " --pin 60:" + source + ":99999 --out " + pinned);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no frame 99999"), std::string::npos) << r.output;
}

TEST_F(Cli, StreamsSpeechInChunksAndReportsWhatTheStreamDid) {
  const std::string out = *work_ + "/streamed.c2m", report_path = *work_ + "/stream.json";
  test::CommandRun r = run("stream --model " + *pack_ + " --audio " + *audio_ +
                           " --steps 3 --lookahead 0.2 --hop 3 --chunk-ms 40 --quiet --out " + out + " --report " +
                           report_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Motion m = read_motion(out);
  const int64_t samples = load_speech(*audio_).waveform.size();
  EXPECT_EQ(m.frames, (samples * 15 + 15999) / 16000);
  EXPECT_EQ(m.provenance.at("generator"), "c2g2 stream");
  const nlohmann::json report = nlohmann::json::parse(read_file(report_path, 1 << 20));
  EXPECT_EQ(test::schema_errors("stream_report.schema.json", report), std::vector<std::string>{});
  EXPECT_EQ(report["frames"], m.frames);
  EXPECT_EQ(report["chunks"], (samples + 639) / 640);
  EXPECT_EQ(report["hops"], (m.frames + 2) / 3);
  EXPECT_DOUBLE_EQ(report["latency_setting_ms"].get<double>(), 200);  // the look-ahead, as long as the hop
  EXPECT_GT(report["realtime_factor"].get<double>(), 0);
  EXPECT_GT(report["offline_p99_step_deg"].get<double>(), 0);
  EXPECT_TRUE(report["playback_delay_ms"].is_null());
  EXPECT_FALSE(report["settings"]["real_length"].get<bool>());
  ASSERT_FALSE(report["events"].empty());
  std::set<std::string> kinds;
  for (const nlohmann::json& event : report["events"]) kinds.insert(event["kind"].get<std::string>());
  EXPECT_EQ(kinds, (std::set<std::string>{"speech_onset", "stroke"}));

  EXPECT_EQ(m.provenance.at("kernels"), report["settings"]["kernels"]);

  // At the clock's pace, with a game thread reading at 60 Hz, on the kernels of an AVX2 machine (or less).
  r = run("stream --model " + *pack_ + " --text \"Hello there.\" --steps 3 --realtime --isa avx2 --quiet --out " +
          out + " --report " + report_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json live = nlohmann::json::parse(read_file(report_path, 1 << 20));
  EXPECT_EQ(test::schema_errors("stream_report.schema.json", live), std::vector<std::string>{});
  EXPECT_TRUE(live["settings"]["realtime"].get<bool>());
  EXPECT_NE(live["settings"]["kernels"], "avx512");
  EXPECT_EQ(live["settings"]["precision"], "fp32");
  EXPECT_GE(live["latency_ms"]["p50"].get<double>(), 0);
  // The stream's playback delay: its latency, a frame, the 20 ms chunks and the hops' compute.
  EXPECT_GT(live["playback_delay_ms"].get<double>(), live["latency_setting_ms"].get<double>() + 1000.0 / 15 + 20);

  // Bad settings are refused before anything is written.
  std::filesystem::remove(report_path);
  r = run("stream --model " + *pack_ + " --audio " + *audio_ + " --lookahead 3 --out " + out + " --report " + report_path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("lookahead 3 s is outside"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(report_path));
  r = run("stream --model " + *pack_ + " --audio " + *audio_ + " --out " + out + " --report " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(out), std::string::npos) << r.output;
  r = run("stream --model " + *pack_ + " --audio " + *audio_ + " --isa sse2 --out " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--isa"), std::string::npos) << r.output;
  r = run("stream --model " + *pack_ + " --audio " + *audio_ + " --precision fp16 --out " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--precision"), std::string::npos) << r.output;
}

TEST_F(Cli, StreamsRealLengthOutputFromAReferenceAsGenerateDoes) {
  Motion ref;
  ref.representation = DirRepresentation::kRealLength;
  ref.frames = 1;
  ref.dirs = test::speaker_reference_frame();
  const std::string ref_path = *work_ + "/stream_speaker.json", unit_path = *work_ + "/streamed_unit.json",
                    real_path = *work_ + "/streamed_real.json", report_path = *work_ + "/stream_real_report.json";
  write_motion(ref_path, ref);
  const std::string stream = "stream --model " + *pack_ + " --audio " + *audio_ + " --steps 3 --quiet --report " +
                             report_path;
  test::CommandRun r = run(stream + " --out " + unit_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(stream + " --real-length --reference " + ref_path + " --out " + real_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Motion unit = read_motion(unit_path), real = read_motion(real_path);
  EXPECT_EQ(real.representation, DirRepresentation::kRealLength);
  EXPECT_EQ(real.frames, unit.frames);
  EXPECT_EQ(real.provenance.at("generator"), "c2g2 stream");
  EXPECT_NE(real.dirs, unit.dirs);
  const nlohmann::json report = nlohmann::json::parse(read_file(report_path, 1 << 20));
  EXPECT_EQ(test::schema_errors("stream_report.schema.json", report), std::vector<std::string>{});
  EXPECT_TRUE(report["settings"]["real_length"].get<bool>());
  r = run(stream + " --real-length --out " + real_path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--real-length needs --reference FILE"), std::string::npos) << r.output;
  r = run(stream + " --real-length --reference " + ref_path + " --reference-frame 3 --out " + real_path);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("frame 3 is outside"), std::string::npos) << r.output;
}

TEST_F(Cli, BadInputsGiveClearErrorsAndNoOutputFile) {
  const std::string out = *work_ + "/never.json";
  test::CommandRun r = run("generate --model " + *pack_ + " --audio /nonexistent/speech.wav --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/speech.wav"), std::string::npos) << r.output;
  r = run("generate --model /nonexistent/pack --audio " + *audio_ + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/pack"), std::string::npos) << r.output;
  const std::string garbage = *work_ + "/garbage.wav";
  write_file_atomic(garbage, std::string("RIFF....not audio at all"));
  r = run("generate --model " + *pack_ + " --audio " + garbage + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("garbage.wav"), std::string::npos) << r.output;
  r = run("generate " + fast() + " --inbetween 10-20 --keep " + out + " --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("FIRST:END"), std::string::npos) << r.output;
  r = run("generate " + fast() + " --sampler ddpx --out " + out);
  EXPECT_NE(r.exit_code, 0);
  r = run("generate " + fast() + " --out " + *work_ + "/take.unknownext");
  EXPECT_EQ(r.exit_code, 1);
  r = run("generate " + fast() + " --device tpu --out " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--device: tpu not in {cpu,cuda}"), std::string::npos) << r.output;
  r = run("generate " + fast() + " --device cuda --out " + out);  // a GPU build would write it
  if (r.exit_code != 0) {
    EXPECT_NE(r.output.find("CUDA is not available"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::remove(out);
  r = run("stream --model " + *pack_ + " --audio " + *audio_ + " --steps 2 --quiet --device cuda --out " + out +
          " --report " + *work_ + "/never_report.json");
  if (r.exit_code != 0) EXPECT_NE(r.output.find("CUDA is not available"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out) && r.exit_code != 0);
}

}  // namespace
}  // namespace c2g2
