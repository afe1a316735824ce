// Finite but absurd values, NaN and Inf where they enter, without the model:
// speech samples, motion files (values, frame rates), speaker profiles, a
// pack's mean pose, seed poses, pins and references. Each is refused with a
// message naming the source and the problem and writes nothing, except
// speech beyond full scale, which is clipped with a reported warning.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "audio/audio_report.h"
#include "audio/speech_audio.h"
#include "audio/waveform.h"
#include "core/error.h"
#include "file_state.h"
#include "io/model_pack_manifest.h"
#include "motion/crc32.h"
#include "motion/motion_io.h"
#include "motion/speaker_profile.h"
#include "sampler/generation_plan.h"
#include "test_data.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kHuge = 3e38f;

// The c2g2::Error `call` throws; fails the test when it throws none.
Error refusal(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return Error(ErrorCode::kInternal, "");
}

void expect_message(const Error& e, ErrorCode code, const std::vector<std::string>& parts) {
  EXPECT_EQ(e.code(), code) << e.what();
  for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- Speech ---------------------------------------------------------------

TEST(BadValues, SpeechFileWithNaNIsRefusedNamingTheFile) {
  const std::string path = test::temp_dir("values_audio") + "/nan.wav";
  std::vector<float> samples(16000, 0.1f);
  samples[8000] = kNaN;
  test::write_bytes(path, test::wav_float32_bytes(samples));
  expect_message(refusal([&] { load_speech(path); }), ErrorCode::kInvalidArgument, {path, "frame 8000", "NaN"});
}

TEST(BadValues, SpeechBeyondFullScaleIsClippedWithAWarning) {
  const std::string path = test::temp_dir("values_audio") + "/loud.wav";
  std::vector<float> samples(32000);
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.5f * std::sin(0.05f * float(i));
  samples[1000] = kHuge;
  samples[2000] = -2.5f;
  test::write_bytes(path, test::wav_float32_bytes(samples, 44100));
  const SpeechAudio speech = load_speech(path);
  EXPECT_EQ(speech.report.out_of_range_samples, 2);
  EXPECT_FLOAT_EQ(float(speech.report.out_of_range_peak), kHuge);
  // Clipped before resampling: only the filter's overshoot may exceed 1.
  for (const float v : speech.waveform.samples) ASSERT_LE(std::fabs(v), 1.2f);
  bool warned = false;
  for (const std::string& line : audio_warnings(speech.report))
    warned |= line.find(path) == 0 && line.find("2 samples lie beyond full scale") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(BadValues, CallersSamplesBeyondFullScaleAreClippedToo) {
  std::vector<float> interleaved(2 * 16000, 0.25f);
  interleaved[7] = -kHuge;
  const SpeechAudio speech = convert_to_speech(interleaved.data(), 16000, 2, 16000, "buffer");
  EXPECT_EQ(speech.report.out_of_range_samples, 1);
  EXPECT_FLOAT_EQ(speech.waveform.samples[3], (-1.0f + 0.25f) / 2);
}

// What a run checks of a waveform a C++ host gives (check_speech).
TEST(BadValues, SamplesBeyondTheLimitAreNamed) {
  std::vector<float> samples(16000, 0.0f);
  samples[4000] = kHuge;
  expect_message(refusal([&] { check_samples(samples.data(), 16000, 16000, "audio"); }), ErrorCode::kInvalidArgument,
                 {"audio", "sample 4000", "0.250 s", "beyond the limit of ±4"});
  samples[4000] = std::numeric_limits<float>::infinity();
  expect_message(refusal([&] { check_samples(samples.data(), 16000, 16000, "audio"); }), ErrorCode::kInvalidArgument,
                 {"sample 4000", "infinite"});
}

// ---- Motion files -----------------------------------------------------------

Motion small_motion() {
  Motion m;
  m.frames = 3;
  m.dirs.assign(size_t(3 * m.spec().dir_vec_width()), 0.5f);
  return m;
}

// `motion` encoded as .c2m with its fps field set to `fps` (the checksum redone).
std::string c2m_with_fps(double fps) {
  std::string bytes = encode_motion_c2m(small_motion());
  std::memcpy(&bytes[32], &fps, sizeof fps);
  const uint32_t crc = crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + size_t(i)] = char((crc >> (8 * i)) & 0xFF);
  return bytes;
}

TEST(BadValues, C2mWithADenormalFrameRateIsRefused) {
  const std::string dir = test::temp_dir("values_c2m");
  const std::string path = dir + "/tiny_fps.c2m";
  test::write_bytes(path, c2m_with_fps(5e-324));
  expect_message(refusal([&] { read_motion(path); }), ErrorCode::kParse, {path, "fps", "outside [1, 1000]"});
  for (const double fps : {0.5, 1001.0, double(kNaN), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(decode_motion_c2m(c2m_with_fps(fps), "m.c2m"), Error) << fps;
  EXPECT_EQ(decode_motion_c2m(c2m_with_fps(1.0), "m.c2m").fps, 1.0);
}

TEST(BadValues, MotionJsonWithADenormalFrameRateIsRefused) {
  const std::string path = test::temp_dir("values_json") + "/fps.json";
  nlohmann::json doc = nlohmann::json::parse(encode_motion_json(small_motion()));
  doc["fps"] = 5e-324;
  test::write_bytes(path, doc.dump());
  expect_message(refusal([&] { read_motion(path); }), ErrorCode::kParse, {path, "fps 5e-324", "outside [1, 1000]"});
}

TEST(BadValues, MotionsAreCheckedBeforeTheyAreWritten) {
  const std::string dir = test::temp_dir("values_write");
  const test::FolderSnapshot folder(dir);
  Motion m = small_motion();
  m.fps = 5e-324;
  expect_message(refusal([&] { write_motion(dir + "/out.c2m", m); }), ErrorCode::kInvalidArgument,
                 {"fps 4.94066e-324", "outside [1, 1000]"});
  m.fps = 15;
  m.dirs[4] = -kNaN;
  expect_message(refusal([&] { write_motion(dir + "/out.json", m); }), ErrorCode::kInvalidArgument,
                 {"frame 0, bone 1, axis y", "NaN"});
  EXPECT_TRUE(folder.added().empty());
}

// ---- Speaker profiles -------------------------------------------------------

TEST(BadValues, SpeakerProfileWithAbsurdBonesIsRefusedNamingTheFile) {
  const std::string dir = test::temp_dir("values_speaker");
  SpeakerProfile profile;
  profile.name = "speaker";
  profile.bone_vectors = test::speaker_reference_frame();
  nlohmann::json doc = nlohmann::json::parse(encode_speaker_profile(profile));
  for (const double bad : {3e38, 1e39, 11.0}) {
    doc["bone_vectors"][4][0] = bad;
    const std::string path = dir + "/speaker.json";
    test::write_bytes(path, doc.dump());
    expect_message(refusal([&] { read_speaker_profile(path); }), ErrorCode::kParse, {path, "bone 4"});
  }
}

// ---- A pack's manifest ------------------------------------------------------

std::string default_manifest() { return read_text(test::default_model_dir() + "/manifest.json"); }

TEST(BadValues, MeanPoseOutOfRangeIsRefused) {
  for (const double bad : {1e39, 3e38, 20.0}) {
    nlohmann::json doc = nlohmann::json::parse(default_manifest());
    doc["mean_dir_vec"][7] = bad;
    const std::string dir = test::temp_dir("values_manifest");
    test::write_bytes(dir + "/manifest.json", doc.dump());
    expect_message(refusal([&] { read_model_pack_manifest(dir); }), ErrorCode::kParse,
                   {dir + "/manifest.json", "mean_dir_vec"});
  }
}

// ---- Seed poses, pins, references ------------------------------------------

class BadRunValues : public ::testing::Test {
 protected:
  const ModelPackManifest manifest = parse_model_pack_manifest(default_manifest(), "manifest.json");
  GenerationOptions options;

  Error refused_plan() {
    return refusal([&] { plan_generation(manifest, true, options, 100); });
  }
};

TEST_F(BadRunValues, SeedPosesBeyondUnitLengthAreRefused) {
  options.seed_poses.assign(size_t(manifest.n_pre_poses * manifest.pose_dim), 0.5f);
  options.seed_poses[manifest.pose_dim + 4] = kHuge;
  expect_message(refused_plan(), ErrorCode::kInvalidArgument, {"seed poses", "bone 1 of frame 1", "more than"});
  options.seed_poses[manifest.pose_dim + 4] = kNaN;
  expect_message(refused_plan(), ErrorCode::kInvalidArgument, {"seed poses", "NaN"});
}

TEST_F(BadRunValues, PinsOfAbsurdLengthAreRefused) {
  options.pins.push_back({10, std::vector<float>(size_t(manifest.pose_dim), 0.5f)});
  options.pins[0].pose[9] = 1e18f;  // its square overflows float32
  expect_message(refused_plan(), ErrorCode::kInvalidArgument, {"the pin at frame 10", "bone 3", "more than"});
}

TEST_F(BadRunValues, ReferenceFramesOfAbsurdLengthAreRefused) {
  options.reference_frame = test::speaker_reference_frame();
  options.reference_frame[0] = kHuge;
  expect_message(refused_plan(), ErrorCode::kInvalidArgument, {"reference frame", "bone 0", "more than"});
  options.reference_frame = test::speaker_reference_frame(100.0);  // centimetres
  expect_message(refused_plan(), ErrorCode::kInvalidArgument, {"reference frame", "limit of 10"});
}

TEST_F(BadRunValues, PlausibleValuesPass) {
  options.seed_poses.assign(size_t(manifest.n_pre_poses * manifest.pose_dim), 0.5f);
  options.pins.push_back({10, std::vector<float>(size_t(manifest.pose_dim), 0.5f)});
  options.reference_frame = test::speaker_reference_frame();
  EXPECT_NO_THROW(plan_generation(manifest, true, options, 100));
}

}  // namespace
}  // namespace c2g2
