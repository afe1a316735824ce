// The header-only C++ wrapper (c2g2/c2g2.hpp, c2g2/c2g2_plugin.hpp) over
// libc2g2.so, on the shipped model with generated speech: exceptions carry
// the status and the library's message, handles move, buffers come back as
// vectors, run options and the progress callback reach the run, and a take
// goes onto the mannequin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "c2g2/c2g2_plugin.hpp"
#include "test_paths.h"

namespace {

static_assert(!std::is_copy_constructible_v<c2g2::Model> && std::is_nothrow_move_constructible_v<c2g2::Model>);
static_assert(!std::is_copy_constructible_v<c2g2::Session> && std::is_nothrow_move_constructible_v<c2g2::Session>);
static_assert(!std::is_copy_assignable_v<c2g2::Motion> && std::is_nothrow_move_assignable_v<c2g2::Motion>);
static_assert(!std::is_copy_constructible_v<c2g2::Clip> && !std::is_copy_constructible_v<c2g2::Character>);

constexpr int32_t kRate = 16000;

// Two seconds of a 170 Hz tone pulsing at syllable rate.
std::vector<float> pulsing_tone() {
  std::vector<float> samples(2 * kRate);
  for (size_t i = 0; i < samples.size(); ++i) {
    const double t = double(i) / kRate;
    samples[i] = float(0.3 * std::sin(2 * M_PI * 4.0 * t) * std::sin(2 * M_PI * 170.0 * t));
  }
  return samples;
}

c2g2::RunOptions two_ddim_steps(uint64_t seed) {
  c2g2::RunOptions options;
  options.sampler = C2G2_SAMPLER_DDIM;
  options.steps = 2;
  options.seed = seed;
  options.threads = 1;
  return options;
}

// Runs `call`, expecting a c2g2::Error; returns it.
template <typename Call>
c2g2::Error error_of(Call&& call) {
  try {
    call();
  } catch (const c2g2::Error& error) {
    return error;
  }
  ADD_FAILURE() << "no c2g2::Error was thrown";
  return c2g2::Error(C2G2_OK, "");
}

class CppWrapper : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = c2g2::Model::load(C2G2_DEFAULT_MODEL_DIR); }
  static void TearDownTestSuite() { model_ = c2g2::Model(); }

  static c2g2::Session session_with_speech() {
    c2g2::Session session(model_);
    session.set_speech_samples(pulsing_tone(), 1, kRate);
    return session;
  }

  static inline c2g2::Model model_;
};

TEST_F(CppWrapper, ChecksTheAbiOfEveryStruct) {
  EXPECT_NO_THROW(c2g2::check_abi());
  EXPECT_NO_THROW(c2g2::check_plugin_abi());
  EXPECT_EQ(c2g2::version_string(), std::string(c2g2_version_string()));
}

TEST_F(CppWrapper, ErrorsCarryTheStatusAndTheLibrarysMessage) {
  const c2g2::Error missing = error_of([] { c2g2::Model::load("/nonexistent/pack.c2g2"); });
  EXPECT_EQ(missing.status(), C2G2_IO);
  EXPECT_NE(std::string(missing.what()).find("/nonexistent/pack.c2g2"), std::string::npos) << missing.what();
  const c2g2::Error short_dirs = error_of([] { c2g2::Motion::create("ted_expressive", 0, 15.0, 1, {0.f, 1.f}); });
  EXPECT_EQ(short_dirs.status(), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(short_dirs.what()).find("count"), std::string::npos) << short_dirs.what();
  // The message is copied when the call fails, so a later failure does not change it.
  const std::string first = missing.what();
  error_of([] { c2g2::Model::load("/another/missing/pack"); });
  EXPECT_EQ(missing.what(), first);
}

TEST_F(CppWrapper, DescribesTheModelAndItsOptionLimits) {
  EXPECT_EQ(model_.skeleton(), "ted_expressive");
  EXPECT_EQ(model_.pose_dim(), 126);
  EXPECT_DOUBLE_EQ(model_.fps(), 15.0);
  EXPECT_NE(model_.manifest_json().find("\"sampler_defaults\""), std::string::npos);
  const c2g2::OptionLimits limits = model_.option_limits();
  EXPECT_EQ(limits.struct_size, sizeof(c2g2_option_limits));
  EXPECT_EQ(limits.max_ddim_steps, 500);
  EXPECT_EQ(limits.default_seed, 10u);
  EXPECT_DOUBLE_EQ(limits.default_guidance_scale, model_.guidance_scale());
}

TEST_F(CppWrapper, GeneratesWithRunOptionsAndInbetweens) {
  c2g2::Session session = session_with_speech();
  session.set_seed(1);
  const c2g2::Take take = session.generate(two_ddim_steps(5));
  ASSERT_TRUE(take.unit);
  EXPECT_FALSE(take.real) << "no reference: no real-length motion";
  const int64_t frames = session.take_frame_count();
  EXPECT_EQ(take.unit.frame_count(), frames);
  EXPECT_EQ(take.unit.provenance("steps"), "2");
  EXPECT_EQ(take.unit.provenance("seed"), "5") << "the run's options, not the sticky seed";
  const std::vector<float> dirs = take.unit.dirs();
  ASSERT_EQ(dirs.size(), size_t(frames) * 126);
  EXPECT_EQ(session.generate(two_ddim_steps(5)).unit.dirs(), dirs) << "same seed and options: same motion";

  const c2g2::Take edited = session.inbetween(two_ddim_steps(6), take.unit, 10, 20);
  const std::vector<float> after = edited.unit.dirs();
  ASSERT_EQ(after.size(), dirs.size());
  EXPECT_TRUE(std::equal(dirs.begin(), dirs.begin() + 4 * 126, after.begin())) << "frames far before the interval";
  EXPECT_FALSE(std::equal(dirs.begin() + 10 * 126, dirs.begin() + 20 * 126, after.begin() + 10 * 126));

  const c2g2::Error refused = error_of([&] {
    c2g2::RunOptions options = two_ddim_steps(5);
    options.steps = model_.option_limits().max_ddim_steps + 1;
    session.generate(options);
  });
  EXPECT_EQ(refused.status(), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(refused.what()).find("DDIM takes 1 to 500 steps"), std::string::npos) << refused.what();
}

TEST_F(CppWrapper, ReturnsBuffersAsVectors) {
  c2g2::Session session = session_with_speech();
  EXPECT_EQ(int64_t(session.speech().size()), session.speech_sample_count());
  EXPECT_EQ(session.speech_sample_count(), 2 * kRate);
  const c2g2::Take take = session.generate(two_ddim_steps(3));
  session.set_pin(12, take.unit, 3);
  session.set_pin(4, take.unit, 8);
  EXPECT_EQ(session.pin_frames(), (std::vector<int64_t>{4, 12}));
  session.clear_pins();
  EXPECT_TRUE(session.pin_frames().empty());
  const std::vector<uint8_t> c2m = take.unit.encode(C2G2_MOTION_FORMAT_C2M);
  const c2g2::Motion decoded = c2g2::Motion::decode(c2m.data(), c2m.size(), C2G2_MOTION_FORMAT_C2M);
  EXPECT_EQ(decoded.dirs(), take.unit.dirs());
  EXPECT_EQ(take.unit.joint_parents().size(), size_t(take.unit.joint_count()));
  EXPECT_EQ(take.unit.joint_positions().size(), size_t(take.unit.joint_count() * take.unit.frame_count() * 3));
  for (const double onset : c2g2::detect_onsets(session.speech(), kRate)) EXPECT_TRUE(onset >= 0.0 && onset <= 2.0);
}

TEST_F(CppWrapper, HandlesMoveAndAMovedFromHandleIsRefusedNotUsed) {
  c2g2::Model model = c2g2::Model::load(C2G2_DEFAULT_MODEL_DIR);
  c2g2_model* raw = model.get();
  c2g2::Model moved = std::move(model);
  EXPECT_FALSE(model);
  EXPECT_EQ(moved.get(), raw);
  EXPECT_EQ(error_of([&] { model.pose_dim(); }).status(), C2G2_INVALID_ARGUMENT);

  // The session keeps its model alive, and its progress callback survives a move.
  c2g2::Session first(moved);
  moved = c2g2::Model();
  first.set_speech_samples(pulsing_tone(), 1, kRate);
  int64_t reports = 0, last_done = 0, total_steps = 0;
  first.set_progress([&](int64_t done, int64_t total) {
    ++reports;
    last_done = done;
    total_steps = total;
    return false;
  });
  c2g2::Session second = std::move(first);
  EXPECT_FALSE(first);
  c2g2::Motion take = second.generate(two_ddim_steps(2)).unit;
  EXPECT_GE(reports, 2);
  EXPECT_GE(total_steps, 2);
  EXPECT_EQ(last_done, total_steps) << "the moved session's callback saw the whole run";
  c2g2::Motion other = std::move(take);
  EXPECT_FALSE(take);
  EXPECT_GT(other.frame_count(), 0);
  other = c2g2::Motion();  // move-assigning destroys the motion it held
  EXPECT_FALSE(other);
}

TEST_F(CppWrapper, TheProgressCallbackCancelsAndItsExceptionsComeBackToTheCaller) {
  c2g2::Session session = session_with_speech();
  c2g2::RunOptions four = two_ddim_steps(1);
  four.steps = 4;
  int64_t last_done = 0;
  session.set_progress([&](int64_t done, int64_t total) {
    EXPECT_EQ(total % 4, 0) << "4 steps per window";
    last_done = done;
    return done >= 2;
  });
  EXPECT_EQ(error_of([&] { session.generate(four); }).status(), C2G2_CANCELLED);
  EXPECT_EQ(last_done, 2);

  // An exception must not unwind through the C library: the run stops and the
  // exception itself reaches the caller of generate.
  session.set_progress([](int64_t done, int64_t) -> bool {
    if (done == 1) throw std::logic_error("the host gave up");
    return false;
  });
  try {
    session.generate(four);
    ADD_FAILURE() << "the callback's exception was swallowed";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "the host gave up");
  }
  session.set_progress(nullptr);
  EXPECT_EQ(session.generate(four).unit.provenance("steps"), "4") << "the next run is not affected";
}

TEST_F(CppWrapper, RetargetsOntoTheMannequinAndSamplesAPose) {
  c2g2::Session session = session_with_speech();
  const c2g2::Take take = session.generate(two_ddim_steps(4));
  const c2g2::Character mannequin = c2g2::Character::mannequin();
  const std::vector<std::string> joints = mannequin.joint_names();
  ASSERT_EQ(int32_t(joints.size()), mannequin.joint_count());
  EXPECT_EQ(mannequin.joint_parent(mannequin.find_joint("hips")), -1);
  const std::vector<std::string> presets = c2g2::retarget_presets();
  EXPECT_NE(std::find(presets.begin(), presets.end(), "mixamo"), presets.end());

  c2g2::RetargetOptions upper;
  upper.mask = "upper";
  const c2g2::RetargetMap map = c2g2::RetargetMap::detect(mannequin);
  EXPECT_GT(map.detection_confidence(), 0.9);
  const std::string detection = map.detection_report();
  EXPECT_EQ(detection.find("{"), 0u);
  EXPECT_NE(detection.find("\"method\": \"names and structure\""), std::string::npos) << detection;
  EXPECT_EQ(detection.back(), '}');
  EXPECT_THROW(c2g2::RetargetMap::preset("mixamo").detection_confidence(), c2g2::Error);
  const c2g2::Clip clip = c2g2::retarget(mannequin, take.unit, upper, &map);
  EXPECT_EQ(clip.frame_count(), take.unit.frame_count());
  EXPECT_DOUBLE_EQ(clip.duration(), double(clip.frame_count() - 1) / 15.0);
  std::vector<float> rotations, translations;
  clip.sample_pose(0.7, C2G2_PLAYBACK_CLAMP, rotations, translations);
  ASSERT_EQ(rotations.size(), joints.size() * 4);
  ASSERT_EQ(translations.size(), joints.size() * 3);
  for (size_t j = 0; j < joints.size(); ++j) {
    const float* q = &rotations[4 * j];
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5) << joints[j];
  }
  const std::vector<uint8_t> glb = clip.encode_glb();
  ASSERT_GT(glb.size(), 4u);
  EXPECT_EQ(std::memcmp(glb.data(), "glTF", 4), 0);
  EXPECT_EQ(c2g2::Character::load_glb(glb.data(), glb.size(), "exported").clip_names(),
            std::vector<std::string>{"c2g2_gestures"});
  EXPECT_EQ(mannequin.speaker_reference(model_).size(), 126u);

  c2g2::RetargetOptions tentacles;
  tentacles.mask = "tentacles";
  const c2g2::Error refused = error_of([&] { c2g2::retarget(mannequin, take.unit, tentacles); });
  EXPECT_EQ(refused.status(), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(refused.what()).find("tentacles"), std::string::npos) << refused.what();
}

// Character::load_file passes its options (c2g2_character_load_options) on.
TEST(CppWrapperCharacter, LoadsAFileWithOrWithoutLoadOptions) {
  const c2g2::CharacterLoadOptions defaults;
  EXPECT_EQ(defaults.struct_size, sizeof(c2g2_character_load_options));
  EXPECT_EQ(defaults.allow_outside_uris, 0);
  const std::string path = c2g2::test::temp_dir("cpp_wrapper_character") + "/mannequin.glb";
  const std::vector<uint8_t> glb = c2g2::Character::mannequin().encode_glb();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
  c2g2::CharacterLoadOptions trusted;
  trusted.allow_outside_uris = 1;
  EXPECT_EQ(c2g2::Character::load_file(path).joint_count(), c2g2::Character::load_file(path, trusted).joint_count());
  const c2g2::Error missing = error_of([&] { c2g2::Character::load_file(path + ".absent", trusted); });
  EXPECT_EQ(missing.status(), C2G2_IO);
}

}  // namespace
