// The C ABI (libc2g2.so) on the shipped model pack (models/default):
// loading three ways, generation, real-length output, in-betweening, threads
// (one model, four sessions), cancellation from another thread, objects made
// and freed on another thread, the per-thread last error, and the dynamic
// symbol table. Needs nothing from ../shared.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"
#include "motion/skeleton.h"
#include "io/model_pack_manifest.h"
#include "run_command.h"
#include "test_data.h"
#include "test_paths.h"

namespace {

// Owns a C handle; the destroy function runs at scope end.
template <class T, void (*Destroy)(T*)>
struct Owned {
  T* p = nullptr;
  Owned() = default;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() { Destroy(p); }
  T** out() { return &p; }
};
using Model = Owned<c2g2_model, c2g2_model_destroy>;
using Session = Owned<c2g2_session, c2g2_session_destroy>;
using MotionHandle = Owned<c2g2_motion, c2g2_motion_destroy>;

#define ASSERT_C2G2_OK(call) ASSERT_EQ((call), C2G2_OK) << c2g2_last_error_message()

// About 5 s of speech-like sound at 16 kHz: a gliding tone with syllable-rate
// loudness changes. Deterministic, so runs can be compared.
std::vector<float> test_speech(double seconds = 5.0) {
  std::vector<float> s(static_cast<size_t>(seconds * 16000));
  for (size_t i = 0; i < s.size(); ++i) {
    const double t = double(i) / 16000.0;
    const double envelope = 0.5 + 0.5 * std::sin(2 * M_PI * 4.0 * t);
    s[i] = float(0.3 * envelope * std::sin(2 * M_PI * (140.0 + 40.0 * std::sin(t)) * t));
  }
  return s;
}

std::vector<float> dirs_of(const c2g2_motion* m) {
  size_t n = 0;
  EXPECT_EQ(c2g2_motion_copy_dirs(m, nullptr, 0, &n), C2G2_OK);
  std::vector<float> v(n);
  EXPECT_EQ(c2g2_motion_copy_dirs(m, v.data(), v.size(), &n), C2G2_OK);
  return v;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CApi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pack_ = new std::string(c2g2::test::default_model_dir());
    speech_ = new std::vector<float>(test_speech());
  }
  void SetUp() override {
    ASSERT_C2G2_OK(c2g2_model_load_from_file(pack_->c_str(), model_.out()));
  }

  // A fast session on the shared model with the test speech.
  void make_session(Session& s, uint64_t seed, const c2g2_model* model = nullptr) {
    ASSERT_C2G2_OK(c2g2_session_create(model ? model : model_.p, s.out()));
    ASSERT_C2G2_OK(c2g2_session_set_sampler(s.p, C2G2_SAMPLER_DDIM));
    ASSERT_C2G2_OK(c2g2_session_set_steps(s.p, 4));
    ASSERT_C2G2_OK(c2g2_session_set_seed(s.p, seed));
    ASSERT_C2G2_OK(c2g2_session_set_threads(s.p, 1));
    ASSERT_C2G2_OK(c2g2_session_set_speech_samples(s.p, speech_->data(), int64_t(speech_->size()), 1, 16000));
  }
  std::vector<float> generate(uint64_t seed, const c2g2_model* model = nullptr) {
    Session s;
    make_session(s, seed, model);
    MotionHandle m;
    EXPECT_EQ(c2g2_session_generate(s.p, m.out(), nullptr), C2G2_OK) << c2g2_last_error_message();
    return m.p ? dirs_of(m.p) : std::vector<float>{};
  }

  static std::string* pack_;
  static std::vector<float>* speech_;
  Model model_;
};
std::string* CApi::pack_ = nullptr;
std::vector<float>* CApi::speech_ = nullptr;

TEST_F(CApi, DescribesTheModel) {
  const c2g2::ModelPackManifest pack = c2g2::read_model_pack_manifest(*pack_);
  const char* name = nullptr;
  const char* skeleton = nullptr;
  int32_t pose_dim = 0, seeds = 0, srd = 0;
  double fps = 0;
  ASSERT_C2G2_OK(c2g2_model_name(model_.p, &name));
  ASSERT_C2G2_OK(c2g2_model_skeleton(model_.p, &skeleton));
  ASSERT_C2G2_OK(c2g2_model_pose_dim(model_.p, &pose_dim));
  ASSERT_C2G2_OK(c2g2_model_seed_frame_count(model_.p, &seeds));
  ASSERT_C2G2_OK(c2g2_model_has_speaker_decoder(model_.p, &srd));
  ASSERT_C2G2_OK(c2g2_model_fps(model_.p, &fps));
  EXPECT_EQ(name, pack.name);
  EXPECT_STREQ(skeleton, "ted_expressive");
  EXPECT_EQ(pose_dim, 126);
  EXPECT_EQ(seeds, 4);
  EXPECT_EQ(srd, 1);
  EXPECT_EQ(fps, 15.0);
  double guidance = 0;
  ASSERT_C2G2_OK(c2g2_model_guidance_scale(model_.p, &guidance));
  EXPECT_DOUBLE_EQ(guidance, pack.guidance_scale);  // the value the pack records
  int64_t parameters = 0;
  const char* manifest = nullptr;
  ASSERT_C2G2_OK(c2g2_model_parameter_count(model_.p, &parameters));
  ASSERT_C2G2_OK(c2g2_model_manifest_json(model_.p, &manifest));
  EXPECT_GT(parameters, 1000000);
  EXPECT_NE(std::string(manifest).find("\"" + pack.name + "\""), std::string::npos) << manifest;
  EXPECT_NE(std::string(manifest).find("\"ted_expressive\""), std::string::npos) << manifest;
}

TEST_F(CApi, GeneratesATakeCoveringTheSpeechWithProgress) {
  Session s;
  make_session(s, 3);
  int64_t take_frames = 0;
  ASSERT_C2G2_OK(c2g2_session_take_frame_count(s.p, &take_frames));
  struct Seen {
    int64_t calls = 0, last_done = -1, total = 0;
  } seen;
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(
      s.p,
      [](int64_t done, int64_t total, void* user) -> int32_t {
        auto* seen = static_cast<Seen*>(user);
        ++seen->calls;
        seen->last_done = done;
        seen->total = total;
        return 0;
      },
      &seen));
  MotionHandle unit, real;
  real.p = reinterpret_cast<c2g2_motion*>(&seen);  // must be overwritten with NULL: no reference set
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit.out(), real.out()));
  EXPECT_EQ(real.p, nullptr);
  int64_t frames = 0;
  ASSERT_C2G2_OK(c2g2_motion_frame_count(unit.p, &frames));
  EXPECT_EQ(frames, take_frames);
  EXPECT_GT(frames, 34);  // several windows
  EXPECT_EQ(seen.last_done, seen.total);
  EXPECT_GT(seen.calls, 4);
  const char* sampler = nullptr;
  ASSERT_C2G2_OK(c2g2_motion_provenance(unit.p, "sampler", &sampler));
  EXPECT_STREQ(sampler, "ddim");
  // The take's strokes: frame times, ascending, inside the beat rule's frames 2 .. frames - 2.
  size_t count = 0;
  ASSERT_C2G2_OK(c2g2_motion_strokes(unit.p, nullptr, 0, &count));
  ASSERT_GT(count, 0u);
  std::vector<double> strokes(count);
  ASSERT_C2G2_OK(c2g2_motion_strokes(unit.p, strokes.data(), strokes.size(), &count));
  for (size_t i = 0; i < count; ++i) {
    EXPECT_NEAR(strokes[i] * 15.0, std::round(strokes[i] * 15.0), 1e-9);
    EXPECT_GE(strokes[i], 2.0 / 15.0 - 1e-9);
    EXPECT_LE(strokes[i], double(frames - 2) / 15.0 + 1e-9);
    if (i > 0) EXPECT_GT(strokes[i], strokes[i - 1]);
  }
  // Real-length bone vectors have no strokes to find.
  MotionHandle real_length;
  const std::vector<float> dirs(size_t(frames) * 126, 0.1f);
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_REAL_LENGTH, 15.0, frames, dirs.data(),
                                    dirs.size(), real_length.out()));
  EXPECT_EQ(c2g2_motion_strokes(real_length.p, nullptr, 0, &count), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("real-length"), std::string::npos);
}

TEST_F(CApi, FileMemoryAndReaderLoadsGiveTheSameModel) {
  const std::string manifest = read_bytes(*pack_ + "/manifest.json");
  const std::string weights = read_bytes(*pack_ + "/weights.safetensors");
  Model from_memory, from_reader;
  ASSERT_C2G2_OK(c2g2_model_load_from_memory(manifest.data(), manifest.size(), weights.data(), weights.size(),
                                             "test pack", from_memory.out()));
  struct Files {
    const std::string* manifest;
    const std::string* weights;
    const std::string* of(const char* name) const {
      return std::string(name) == "manifest.json" ? manifest : std::string(name) == "weights.safetensors" ? weights : nullptr;
    }
  } files{&manifest, &weights};
  c2g2_model_reader reader{};
  reader.struct_size = sizeof reader;
  reader.user_data = &files;
  reader.size = [](const char* name, void* user) -> int64_t {
    const std::string* f = static_cast<Files*>(user)->of(name);
    return f ? int64_t(f->size()) : -1;
  };
  reader.read = [](const char* name, uint64_t offset, void* dst, size_t size, void* user) -> int64_t {
    const std::string* f = static_cast<Files*>(user)->of(name);
    if (!f || offset > f->size()) return -1;
    const size_t n = std::min<size_t>({size, f->size() - size_t(offset), 1 << 20});  // short reads on purpose
    std::memcpy(dst, f->data() + offset, n);
    return int64_t(n);
  };
  ASSERT_C2G2_OK(c2g2_model_load_from_reader(&reader, "pak:default", from_reader.out()));
  const std::vector<float> a = generate(7), b = generate(7, from_memory.p), c = generate(7, from_reader.p);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);

  // A reader that fails is reported, naming the source and the file.
  reader.read = [](const char*, uint64_t, void*, size_t, void*) -> int64_t { return -1; };
  Model never;
  EXPECT_EQ(c2g2_model_load_from_reader(&reader, "pak:broken", never.out()), C2G2_IO);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("pak:broken"), std::string::npos) << c2g2_last_error_message();
  EXPECT_EQ(never.p, nullptr);
  reader.struct_size = 8;
  EXPECT_EQ(c2g2_model_load_from_reader(&reader, "pak:old", never.out()), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("struct_size"), std::string::npos);
}

TEST_F(CApi, SameSeedSameMotionOtherSeedOtherMotion) {
  const std::vector<float> a = generate(5), b = generate(5), c = generate(6);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(CApi, SamplerOptionsReachTheSampler) {
  Session s;
  make_session(s, 5);
  MotionHandle ddim4, eta, steps2;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, ddim4.out(), nullptr));
  ASSERT_C2G2_OK(c2g2_session_set_ddim_eta(s.p, 1.0));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, eta.out(), nullptr));
  ASSERT_C2G2_OK(c2g2_session_set_ddim_eta(s.p, 0.0));
  ASSERT_C2G2_OK(c2g2_session_set_steps(s.p, 2));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, steps2.out(), nullptr));
  EXPECT_EQ(dirs_of(ddim4.p), generate(5));
  EXPECT_NE(dirs_of(ddim4.p), dirs_of(eta.p));
  EXPECT_NE(dirs_of(ddim4.p), dirs_of(steps2.p));
  const char* value = nullptr;
  ASSERT_C2G2_OK(c2g2_motion_provenance(steps2.p, "steps", &value));
  EXPECT_STREQ(value, "2");
  ASSERT_C2G2_OK(c2g2_motion_provenance(eta.p, "ddim_eta", &value));
  EXPECT_EQ(std::stod(value), 1.0);
  EXPECT_EQ(c2g2_motion_provenance(eta.p, "no_such_key", &value), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("no_such_key"), std::string::npos);
}

TEST_F(CApi, GuidanceScaleSetsHowMuchTheSpeechSteers) {
  const std::vector<float> reversed(speech_->rbegin(), speech_->rend());
  double own = 0;  // the model's own scale
  ASSERT_C2G2_OK(c2g2_model_guidance_scale(model_.p, &own));
  ASSERT_NE(own, 1.0);
  ASSERT_NE(own, 4.0);
  auto run = [&](double guidance, const std::vector<float>& speech) {
    Session s;
    make_session(s, 5);
    EXPECT_EQ(c2g2_session_set_guidance_scale(s.p, guidance), C2G2_OK) << c2g2_last_error_message();
    EXPECT_EQ(c2g2_session_set_speech_samples(s.p, speech.data(), int64_t(speech.size()), 1, 16000), C2G2_OK);
    MotionHandle m;
    EXPECT_EQ(c2g2_session_generate(s.p, m.out(), nullptr), C2G2_OK) << c2g2_last_error_message();
    const char* value = nullptr;
    EXPECT_EQ(c2g2_motion_provenance(m.p, "guidance_scale", &value), C2G2_OK);
    EXPECT_DOUBLE_EQ(std::stod(value), guidance < 0 ? own : guidance);
    return dirs_of(m.p);
  };
  const std::vector<float> model_own = generate(5);
  // The model's own scale, given explicitly or restored by a negative value.
  EXPECT_EQ(run(own, *speech_), model_own);
  EXPECT_EQ(run(-1.0, *speech_), model_own);
  const std::vector<float> plain = run(1.0, *speech_), strong = run(4.0, *speech_);
  EXPECT_NE(plain, model_own);
  EXPECT_NE(strong, model_own);
  // Other speech moves the motion, unless guidance 0 drops the condition altogether.
  EXPECT_NE(run(own, reversed), model_own);
  EXPECT_EQ(run(0.0, reversed), run(0.0, *speech_));

  Session s;
  make_session(s, 5);
  EXPECT_EQ(c2g2_session_set_guidance_scale(s.p, std::nan("")), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("guidance"), std::string::npos) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_session_set_guidance_scale(s.p, 100.5), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_guidance_scale(nullptr, 1.0), C2G2_INVALID_ARGUMENT);
  double unused = 0;
  EXPECT_EQ(c2g2_model_guidance_scale(nullptr, &unused), C2G2_INVALID_ARGUMENT);
}

TEST_F(CApi, RealLengthOutputWithAReference) {
  const std::vector<float> ref = c2g2::test::speaker_reference_frame();
  Session s;
  make_session(s, 2);
  EXPECT_EQ(c2g2_session_set_reference(s.p, ref.data(), 3), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("126"), std::string::npos) << c2g2_last_error_message();
  ASSERT_C2G2_OK(c2g2_session_set_reference(s.p, ref.data(), ref.size()));
  MotionHandle unit, real;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit.out(), real.out()));
  ASSERT_NE(real.p, nullptr);
  int32_t representation = -1;
  ASSERT_C2G2_OK(c2g2_motion_representation(real.p, &representation));
  EXPECT_EQ(representation, C2G2_REPRESENTATION_REAL_LENGTH);
  int64_t unit_frames = 0, real_frames = 0;
  ASSERT_C2G2_OK(c2g2_motion_frame_count(unit.p, &unit_frames));
  ASSERT_C2G2_OK(c2g2_motion_frame_count(real.p, &real_frames));
  EXPECT_EQ(unit_frames, real_frames);

  // The same reference from a real-length motion frame.
  MotionHandle ref_motion;
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_REAL_LENGTH, 15.0, 1, ref.data(), ref.size(),
                                    ref_motion.out()));
  ASSERT_C2G2_OK(c2g2_session_set_reference_from_motion(s.p, ref_motion.p, 0));
  MotionHandle unit2, real2;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit2.out(), real2.out()));
  EXPECT_EQ(dirs_of(real.p), dirs_of(real2.p));
  EXPECT_EQ(c2g2_session_set_reference_from_motion(s.p, ref_motion.p, 5), C2G2_INVALID_ARGUMENT);

  // ... and from a file, as the CLI's --reference takes it.
  const std::string path = c2g2::test::temp_dir("capi_reference") + "/speaker.json";
  ASSERT_C2G2_OK(c2g2_motion_write_file(ref_motion.p, path.c_str(), 0));
  ASSERT_C2G2_OK(c2g2_session_set_reference_file(s.p, path.c_str(), 0));
  MotionHandle unit3, real3;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit3.out(), real3.out()));
  EXPECT_EQ(dirs_of(real.p), dirs_of(real3.p));

  // Turning the reference off turns real-length output off.
  ASSERT_C2G2_OK(c2g2_session_set_reference(s.p, nullptr, 0));
  MotionHandle unit4, real4;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit4.out(), real4.out()));
  EXPECT_EQ(real4.p, nullptr);
  EXPECT_EQ(dirs_of(unit.p), dirs_of(unit4.p));
}

TEST_F(CApi, InbetweenChangesOnlyTheIntervalAndItsBlendFrames) {
  Session s;
  make_session(s, 1);
  MotionHandle keep, edited;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, keep.out(), nullptr));
  ASSERT_C2G2_OK(c2g2_session_set_seed(s.p, 2));
  ASSERT_C2G2_OK(c2g2_session_inbetween(s.p, keep.p, 40, 60, edited.out(), nullptr));
  const std::vector<float> before = dirs_of(keep.p), after = dirs_of(edited.p);
  ASSERT_EQ(before.size(), after.size());
  const size_t width = 126, frames = before.size() / width;
  for (size_t f = 0; f < frames; ++f) {
    const bool same = std::equal(before.begin() + f * width, before.begin() + (f + 1) * width, after.begin() + f * width);
    if (f < 36 || f >= 64) EXPECT_TRUE(same) << "frame " << f << " outside the edit changed";
    if (f >= 40 && f < 60) EXPECT_FALSE(same) << "frame " << f << " inside the edit was not regenerated";
  }
  MotionHandle never;
  EXPECT_EQ(c2g2_session_inbetween(s.p, keep.p, 60, 40, never.out(), nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(never.p, nullptr);
}

// Frame `f` of a motion's direction vectors.
std::vector<float> frame_of(const std::vector<float>& dirs, size_t f, size_t width = 126) {
  return std::vector<float>(dirs.begin() + f * width, dirs.begin() + (f + 1) * width);
}

float max_abs_difference(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

// The largest change between consecutive frames of [first, last).
float largest_step(const std::vector<float>& dirs, size_t first, size_t last) {
  float worst = 0;
  for (size_t f = first; f + 1 < last; ++f) worst = std::max(worst, max_abs_difference(frame_of(dirs, f), frame_of(dirs, f + 1)));
  return worst;
}

TEST_F(CApi, PinnedTakesPassThroughThePoseAndKeepFramesFarFromIt) {
  Session s;
  make_session(s, 3);
  MotionHandle free_take, pinned;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, free_take.out(), nullptr));
  const std::vector<float> free_dirs = dirs_of(free_take.p);
  // Pin frame 50 to the pose the free take has at frame 10: a real pose that
  // the take does not have at 50.
  const std::vector<float> pose = frame_of(free_dirs, 10);
  ASSERT_GT(max_abs_difference(pose, frame_of(free_dirs, 50)), 0.1f);
  ASSERT_C2G2_OK(c2g2_session_set_pin_from_motion(s.p, 50, free_take.p, 10));
  ASSERT_C2G2_OK(c2g2_session_set_pin_radius(s.p, 6));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, pinned.out(), nullptr));
  const std::vector<float> pinned_dirs = dirs_of(pinned.p);
  ASSERT_EQ(pinned_dirs.size(), free_dirs.size());
  EXPECT_LT(max_abs_difference(frame_of(pinned_dirs, 50), pose), 1e-5f);
  // Only the radius around the pin and the 4 blend frames beyond it change.
  const size_t frames = free_dirs.size() / 126;
  for (size_t f = 0; f < frames; ++f)
    if (f < 50 - 6 - 4 || f > 50 + 6 + 4)
      EXPECT_EQ(frame_of(pinned_dirs, f), frame_of(free_dirs, f)) << "frame " << f << " far from the pin changed";
  EXPECT_NE(frame_of(pinned_dirs, 48), frame_of(free_dirs, 48));
  // The motion leads into the pose rather than jumping to it: no step around
  // the pin is larger than twice the free take's largest step.
  EXPECT_LT(largest_step(pinned_dirs, 40, 61), 2.0f * largest_step(free_dirs, 0, frames))
      << "the pinned take jumps near the pin";
}

TEST_F(CApi, InbetweenHonoursThePinsInsideItsInterval) {
  Session s;
  make_session(s, 4);
  MotionHandle keep, edited;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, keep.out(), nullptr));
  const std::vector<float> before = dirs_of(keep.p);
  ASSERT_C2G2_OK(c2g2_session_set_pin_from_motion(s.p, 45, keep.p, 5));   // inside [30, 60)
  ASSERT_C2G2_OK(c2g2_session_set_pin_from_motion(s.p, 10, keep.p, 50));  // outside: a kept frame
  ASSERT_C2G2_OK(c2g2_session_inbetween(s.p, keep.p, 30, 60, edited.out(), nullptr));
  const std::vector<float> after = dirs_of(edited.p);
  EXPECT_LT(max_abs_difference(frame_of(after, 45), frame_of(before, 5)), 1e-5f);
  EXPECT_EQ(frame_of(after, 10), frame_of(before, 10)) << "a pin outside the interval moved a kept frame";
  EXPECT_EQ(frame_of(after, 20), frame_of(before, 20));
}

TEST_F(CApi, PinsAreKeptInOrderAndBadOnesNamed) {
  Session s;
  make_session(s, 5);
  std::vector<float> pose(126, 0.0f);
  for (size_t b = 0; b < 42; ++b) pose[3 * b + 1] = 1.0f;
  ASSERT_C2G2_OK(c2g2_session_set_pin(s.p, 30, pose.data(), pose.size()));
  ASSERT_C2G2_OK(c2g2_session_set_pin(s.p, 12, pose.data(), pose.size()));
  ASSERT_C2G2_OK(c2g2_session_set_pin(s.p, 30, pose.data(), pose.size()));  // replaces
  size_t n = 0;
  ASSERT_C2G2_OK(c2g2_session_pin_frames(s.p, nullptr, 0, &n));
  ASSERT_EQ(n, 2u);
  int64_t frames[2] = {0, 0};
  ASSERT_C2G2_OK(c2g2_session_pin_frames(s.p, frames, 2, &n));
  EXPECT_EQ(frames[0], 12);
  EXPECT_EQ(frames[1], 30);

  EXPECT_EQ(c2g2_session_set_pin(s.p, 5, pose.data(), 125), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("126"), std::string::npos) << c2g2_last_error_message();
  std::vector<float> bad = pose;
  bad[7] = NAN;
  EXPECT_EQ(c2g2_session_set_pin(s.p, 5, bad.data(), bad.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("bone 2"), std::string::npos) << c2g2_last_error_message();
  EXPECT_EQ(c2g2_session_set_pin(s.p, -1, pose.data(), pose.size()), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_remove_pin(s.p, 13), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("13"), std::string::npos);
  EXPECT_EQ(c2g2_session_set_pin_radius(s.p, 0), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_pin_radius(s.p, 61), C2G2_INVALID_ARGUMENT);

  MotionHandle pinned;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, pinned.out(), nullptr));
  const std::vector<float> dirs = dirs_of(pinned.p);
  EXPECT_LT(max_abs_difference(frame_of(dirs, 12), pose), 1e-6f);

  // A pin beyond the take fails the run and names the pin.
  int64_t take_frames = 0;
  ASSERT_C2G2_OK(c2g2_session_take_frame_count(s.p, &take_frames));
  ASSERT_C2G2_OK(c2g2_session_set_pin(s.p, take_frames + 3, pose.data(), pose.size()));
  MotionHandle never;
  EXPECT_EQ(c2g2_session_generate(s.p, never.out(), nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(never.p, nullptr);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("frame " + std::to_string(take_frames + 3)), std::string::npos)
      << c2g2_last_error_message();
  ASSERT_C2G2_OK(c2g2_session_remove_pin(s.p, take_frames + 3));
  ASSERT_C2G2_OK(c2g2_session_clear_pins(s.p));
  ASSERT_C2G2_OK(c2g2_session_pin_frames(s.p, nullptr, 0, &n));
  EXPECT_EQ(n, 0u);
}

TEST_F(CApi, SpeechAndItsOnsetsCanBeReadBack) {
  Session s;
  make_session(s, 1);
  size_t n = 0;
  ASSERT_C2G2_OK(c2g2_session_copy_speech(s.p, nullptr, 0, &n));
  ASSERT_EQ(n, speech_->size());
  std::vector<float> copy(n);
  ASSERT_C2G2_OK(c2g2_session_copy_speech(s.p, copy.data(), copy.size(), &n));
  EXPECT_EQ(copy, *speech_);
  EXPECT_EQ(c2g2_session_copy_speech(s.p, copy.data(), 10, &n), C2G2_INVALID_ARGUMENT);

  // Clicks at 0.5, 1.25 and 2.0 s in silence: onsets found near each.
  std::vector<float> clicks(16000 * 3, 0.0f);
  for (double t : {0.5, 1.25, 2.0})
    for (int i = 0; i < 400; ++i) clicks[size_t(t * 16000) + size_t(i)] = float(0.8 * std::sin(i * 0.7) * std::exp(-i / 80.0));
  ASSERT_C2G2_OK(c2g2_detect_onsets(clicks.data(), int64_t(clicks.size()), 16000, nullptr, 0, &n));
  std::vector<double> onsets(n);
  ASSERT_C2G2_OK(c2g2_detect_onsets(clicks.data(), int64_t(clicks.size()), 16000, onsets.data(), n, &n));
  // Every click has an onset just after it, and every onset belongs to a click.
  const double click_times[3] = {0.5, 1.25, 2.0};
  for (double t : click_times)
    EXPECT_TRUE(std::any_of(onsets.begin(), onsets.end(), [t](double o) { return o >= t - 0.01 && o < t + 0.05; }))
        << "no onset at the click at " << t << " s";
  for (double o : onsets)
    EXPECT_TRUE(std::any_of(std::begin(click_times), std::end(click_times),
                            [o](double t) { return o >= t - 0.01 && o < t + 0.08; }))
        << "onset at " << o << " s with no click";
  clicks[100] = NAN;
  EXPECT_EQ(c2g2_detect_onsets(clicks.data(), int64_t(clicks.size()), 16000, nullptr, 0, &n), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("sample 100"), std::string::npos);
  EXPECT_EQ(c2g2_detect_onsets(clicks.data(), int64_t(clicks.size()), 100, nullptr, 0, &n), C2G2_INVALID_ARGUMENT);
}

TEST_F(CApi, JointParentsDescribeATreeWithOneRoot) {
  const std::vector<float> dirs = generate(1);
  MotionHandle m;
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, int64_t(dirs.size() / 126),
                                    dirs.data(), dirs.size(), m.out()));
  size_t n = 0;
  ASSERT_C2G2_OK(c2g2_motion_joint_parents(m.p, nullptr, 0, &n));
  ASSERT_EQ(n, 43u);
  std::vector<int32_t> parents(n);
  ASSERT_C2G2_OK(c2g2_motion_joint_parents(m.p, parents.data(), n, &n));
  EXPECT_EQ(parents[0], -1);
  EXPECT_EQ(std::count(parents.begin(), parents.end(), -1), 1);
  EXPECT_EQ(parents[1], 0);   // neck on spine
  EXPECT_EQ(parents[4], 2);   // left elbow on left shoulder
  EXPECT_EQ(parents[6], 4);   // left wrist on left elbow
}

TEST_F(CApi, ACharactersOwnBoneLengthsMakeASpeakerReference) {
  c2g2_character* mannequin = nullptr;
  ASSERT_C2G2_OK(c2g2_character_create_mannequin(0, &mannequin));
  size_t n = 0;
  ASSERT_C2G2_OK(c2g2_character_speaker_reference(mannequin, nullptr, model_.p, 0, nullptr, 0, &n));
  ASSERT_EQ(n, 126u);
  std::vector<float> metres(n), normalized(n);
  ASSERT_C2G2_OK(c2g2_character_speaker_reference(mannequin, nullptr, model_.p, 0, metres.data(), n, &n));
  ASSERT_C2G2_OK(c2g2_character_speaker_reference(mannequin, nullptr, model_.p, 1, normalized.data(), n, &n));
  const c2g2::SkeletonSpec& spec = c2g2::skeleton_spec(c2g2::SkeletonKind::kTedExpressive);
  auto length = [](const std::vector<float>& v, size_t b) {
    return std::sqrt(v[3 * b] * v[3 * b] + v[3 * b + 1] * v[3 * b + 1] + v[3 * b + 2] * v[3 * b + 2]);
  };
  // A 1.75 m mannequin: upper arms of a few decimetres, left and right alike.
  EXPECT_GT(length(metres, 3), 0.2f);
  EXPECT_LT(length(metres, 3), 0.4f);
  EXPECT_NEAR(length(metres, 3), length(metres, 20), 1e-4f);
  // Normalising scales every bone alike, to the reconstruction lengths' sum.
  double total = 0, canonical = 0;
  for (size_t b = 0; b < 42; ++b) {
    total += length(normalized, b);
    canonical += spec.bones[b].length;
    EXPECT_NEAR(length(normalized, b) / length(metres, b), length(normalized, 0) / length(metres, 0), 1e-4f);
  }
  EXPECT_NEAR(total, canonical, 1e-3);
  // Each bone points along the model's mean pose.
  const std::vector<float> mean = c2g2::read_model_pack_manifest(*pack_).mean_dir_vec;
  ASSERT_EQ(mean.size(), 126u);
  for (size_t b = 0; b < 42; ++b) {
    const float* m = mean.data() + 3 * b;
    const float cosine = (m[0] * metres[3 * b] + m[1] * metres[3 * b + 1] + m[2] * metres[3 * b + 2]) /
                         (std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]) * length(metres, b));
    EXPECT_GT(cosine, 0.999f) << "bone " << b;
  }
  // It drives real-length output.
  Session s;
  make_session(s, 1);
  ASSERT_C2G2_OK(c2g2_session_set_reference(s.p, normalized.data(), normalized.size()));
  MotionHandle unit, real;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, unit.out(), real.out()));
  EXPECT_NE(real.p, nullptr);
  EXPECT_EQ(c2g2_character_speaker_reference(mannequin, nullptr, nullptr, 1, nullptr, 0, &n), C2G2_INVALID_ARGUMENT);
  c2g2_character_destroy(mannequin);
}

TEST_F(CApi, SeedPosesChangeTheStart) {
  Session s;
  make_session(s, 4);
  MotionHandle plain, seeded;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, plain.out(), nullptr));
  std::vector<float> poses = dirs_of(plain.p);
  poses.resize(4 * 126);
  for (size_t i = 0; i < poses.size(); i += 3) poses[i] = -poses[i];  // a mirrored start
  EXPECT_EQ(c2g2_session_set_seed_poses(s.p, poses.data(), 10), C2G2_INVALID_ARGUMENT);
  ASSERT_C2G2_OK(c2g2_session_set_seed_poses(s.p, poses.data(), poses.size()));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, seeded.out(), nullptr));
  EXPECT_NE(dirs_of(plain.p), dirs_of(seeded.p));
  // The same seed poses taken from a motion's first frames.
  MotionHandle poses_motion, from_motion;
  ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, 4, poses.data(), poses.size(),
                                    poses_motion.out()));
  ASSERT_C2G2_OK(c2g2_session_set_seed_poses_from_motion(s.p, poses_motion.p));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, from_motion.out(), nullptr));
  EXPECT_EQ(dirs_of(seeded.p), dirs_of(from_motion.p));
  ASSERT_C2G2_OK(c2g2_session_set_seed_poses(s.p, nullptr, 0));
  MotionHandle again;
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, again.out(), nullptr));
  EXPECT_EQ(dirs_of(plain.p), dirs_of(again.p));
}

TEST_F(CApi, OneModelFourSessionsOnFourThreadsMatchSerialRuns) {
  std::vector<std::vector<float>> serial;
  for (uint64_t seed = 1; seed <= 4; ++seed) serial.push_back(generate(seed));
  std::vector<std::vector<float>> parallel(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&, i] { parallel[size_t(i)] = generate(uint64_t(i + 1)); });
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < 4; ++i) {
    ASSERT_FALSE(serial[i].empty());
    EXPECT_EQ(parallel[i], serial[i]) << "session " << i;
  }
}

// The generating thread reports each step; once step 3 is reported, another
// thread cancels and the run must stop before the next step is reported.
TEST_F(CApi, CancelFromAnotherThreadStopsWithinOneStep) {
  Session s;
  make_session(s, 9);
  struct Shared {
    std::mutex mutex;
    std::condition_variable changed;
    int64_t done = -1, total = 0, reports_after_cancel = 0;
    bool cancelled = false;
  } shared;
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(
      s.p,
      [](int64_t done, int64_t total, void* user) -> int32_t {
        auto* sh = static_cast<Shared*>(user);
        std::unique_lock<std::mutex> lock(sh->mutex);
        if (sh->cancelled) ++sh->reports_after_cancel;
        sh->done = done;
        sh->total = total;
        sh->changed.notify_all();
        if (done == 3) sh->changed.wait(lock, [sh] { return sh->cancelled; });  // until the cancel is in
        return 0;
      },
      &shared));
  std::thread canceller([&] {
    std::unique_lock<std::mutex> lock(shared.mutex);
    shared.changed.wait(lock, [&] { return shared.done >= 3; });
    EXPECT_EQ(c2g2_session_cancel(s.p), C2G2_OK);
    shared.cancelled = true;
    shared.changed.notify_all();
  });
  MotionHandle m;
  const c2g2_status status = c2g2_session_generate(s.p, m.out(), nullptr);
  canceller.join();
  EXPECT_EQ(status, C2G2_CANCELLED);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("cancel"), std::string::npos) << c2g2_last_error_message();
  EXPECT_EQ(m.p, nullptr);
  EXPECT_LE(shared.reports_after_cancel, 1);
  EXPECT_LT(shared.done, shared.total);
  // The request was used up: the next run completes.
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(s.p, nullptr, nullptr));
  ASSERT_C2G2_OK(c2g2_session_generate(s.p, m.out(), nullptr));
  EXPECT_NE(m.p, nullptr);
}

TEST_F(CApi, ProgressCallbackReturningNonZeroCancels) {
  Session s;
  make_session(s, 9);
  int64_t last = -1;
  ASSERT_C2G2_OK(c2g2_session_set_progress_callback(
      s.p,
      [](int64_t done, int64_t, void* user) -> int32_t {
        *static_cast<int64_t*>(user) = done;
        return done >= 2 ? 1 : 0;
      },
      &last));
  MotionHandle m;
  EXPECT_EQ(c2g2_session_generate(s.p, m.out(), nullptr), C2G2_CANCELLED);
  EXPECT_EQ(last, 2);
  EXPECT_EQ(m.p, nullptr);
}

TEST_F(CApi, CreateUseAndDestroyOnAnotherThread) {
  std::vector<float> there;
  std::thread worker([&] {
    c2g2_model* model = nullptr;
    ASSERT_EQ(c2g2_model_load_from_file(pack_->c_str(), &model), C2G2_OK);
    there = generate(11, model);
    c2g2_model_destroy(model);
  });
  worker.join();
  EXPECT_EQ(there, generate(11));

  // Made here, destroyed there, in the "wrong" order (model before session).
  Model local;
  ASSERT_C2G2_OK(c2g2_model_load_from_file(pack_->c_str(), local.out()));
  c2g2_session* session = nullptr;
  ASSERT_C2G2_OK(c2g2_session_create(local.p, &session));
  std::thread destroyer([&] {
    c2g2_model_destroy(local.p);
    local.p = nullptr;
    MotionHandle m;
    c2g2_session_set_sampler(session, C2G2_SAMPLER_DDIM);
    c2g2_session_set_steps(session, 2);
    c2g2_session_set_speech_samples(session, speech_->data(), int64_t(speech_->size()), 1, 16000);
    EXPECT_EQ(c2g2_session_generate(session, m.out(), nullptr), C2G2_OK) << "the session keeps its model alive";
    c2g2_session_destroy(session);
  });
  destroyer.join();
}

TEST_F(CApi, ErrorsAreClearAndPerThread) {
  Session s;
  ASSERT_C2G2_OK(c2g2_session_create(model_.p, s.out()));
  MotionHandle m;
  EXPECT_EQ(c2g2_session_generate(s.p, m.out(), nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("no speech"), std::string::npos) << c2g2_last_error_message();
  EXPECT_EQ(m.p, nullptr);
  EXPECT_EQ(c2g2_session_set_sampler(s.p, 7), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("sampler"), std::string::npos);
  EXPECT_EQ(c2g2_session_set_steps(s.p, -1), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_threads(s.p, -2), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("threads"), std::string::npos);
  EXPECT_EQ(c2g2_session_set_threads(s.p, 1025), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_ddim_eta(s.p, std::nan("")), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_speech_file(s.p, "/nonexistent/speech.wav"), C2G2_IO);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("/nonexistent/speech.wav"), std::string::npos);
  const float silence[4] = {0, 0, 0, NAN};
  EXPECT_EQ(c2g2_session_set_speech_samples(s.p, silence, 4, 1, 16000), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_session_set_speech_samples(s.p, silence, 4, 1, 5), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("sample_rate"), std::string::npos);
  const std::string here = c2g2_last_error_message();

  // Another thread has its own message, and failing there leaves ours alone.
  std::string there_before, there_after;
  std::thread other([&] {
    there_before = c2g2_last_error_message();
    c2g2_motion* never = nullptr;
    c2g2_motion_read_file("/nonexistent/other-thread.c2m", &never);
    there_after = c2g2_last_error_message();
  });
  other.join();
  EXPECT_EQ(there_before, "");
  EXPECT_NE(there_after.find("other-thread.c2m"), std::string::npos) << there_after;
  EXPECT_EQ(here, c2g2_last_error_message());
}

TEST_F(CApi, SpeechFromAFileAndFromMemoryAgree) {
  const std::string wav = c2g2::test::wav_pcm16_bytes(*speech_);
  const std::string path = c2g2::test::temp_dir("capi_speech") + "/speech.wav";
  {
    std::ofstream out(path, std::ios::binary);
    out << wav;
  }
  Session from_file, from_memory;
  make_session(from_file, 8);
  make_session(from_memory, 8);
  ASSERT_C2G2_OK(c2g2_session_set_speech_file(from_file.p, path.c_str()));
  ASSERT_C2G2_OK(c2g2_session_set_speech_encoded(from_memory.p, wav.data(), wav.size()));
  int64_t samples = 0;
  ASSERT_C2G2_OK(c2g2_session_speech_sample_count(from_memory.p, &samples));
  EXPECT_EQ(samples, int64_t(speech_->size()));
  MotionHandle a, b;
  ASSERT_C2G2_OK(c2g2_session_generate(from_file.p, a.out(), nullptr));
  ASSERT_C2G2_OK(c2g2_session_generate(from_memory.p, b.out(), nullptr));
  EXPECT_EQ(dirs_of(a.p), dirs_of(b.p));
  EXPECT_EQ(c2g2_session_set_speech_encoded(from_memory.p, "RIFF....nonsense", 16), C2G2_PARSE);
  EXPECT_NE(std::string(c2g2_last_error_message()).find("speech buffer"), std::string::npos) << c2g2_last_error_message();
}

TEST_F(CApi, LogCallbackReceivesAudioWarnings) {
  struct Log {
    std::vector<std::pair<int32_t, std::string>> lines;
  } log;
  c2g2_set_log_callback(
      [](int32_t level, const char* message, void* user) {
        static_cast<Log*>(user)->lines.emplace_back(level, message);
      },
      &log);
  Session s;
  ASSERT_C2G2_OK(c2g2_session_create(model_.p, s.out()));
  const std::vector<float> silence(16000, 0.0f);
  ASSERT_C2G2_OK(c2g2_session_set_speech_samples(s.p, silence.data(), int64_t(silence.size()), 1, 16000));
  c2g2_set_log_callback(nullptr, nullptr);  // back to stderr
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_EQ(log.lines[0].first, C2G2_LOG_WARNING);
  EXPECT_NE(log.lines[0].second.find("silent"), std::string::npos) << log.lines[0].second;
  ASSERT_C2G2_OK(c2g2_session_set_speech_samples(s.p, silence.data(), int64_t(silence.size()), 1, 16000));
  EXPECT_EQ(log.lines.size(), 1u) << "the callback was removed";
}

// The library's dynamic symbols that `nm -D <flags>` lists, without their
// versions (fopen, not fopen@GLIBC_2.2.5).
std::vector<std::string> dynamic_symbols(const char* flags) {
  const c2g2::test::CommandRun r =
      c2g2::test::run_command(std::string("nm -D ") + flags + " " + C2G2_CAPI_LIBRARY + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> names;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t name_begin = line.find_last_of(' ') + 1;
    if (name_begin > 0 && name_begin < line.size()) names.push_back(line.substr(name_begin, line.find('@') - name_begin));
  }
  return names;
}

TEST(CApiLibrary, ExportsOnlyC2g2Symbols) {
  const std::vector<std::string> exported = dynamic_symbols("--defined-only");
  for (const std::string& name : exported)
    EXPECT_EQ(name.rfind("c2g2_", 0), 0u) << "exported symbol outside the C ABI: " << name;
  EXPECT_GT(exported.size(), 40u);
  EXPECT_NE(std::find(exported.begin(), exported.end(), "c2g2_model_load_from_file"), exported.end());
}

// Inside a host the library must not end the process or print to stdout.
// std::terminate is not among these: the compiler calls it where an
// exception would leave a noexcept function, which the C ABI's guard rules out.
TEST(CApiLibrary, ImportsNothingThatExitsAbortsOrPrintsToStdout) {
  std::vector<std::string> forbidden = {"exit", "_exit", "_Exit", "abort", "quick_exit", "at_quick_exit",
                                        "printf", "vprintf", "puts", "putchar", "putchar_unlocked", "__printf_chk",
                                        "__vprintf_chk", "stdout", "_ZSt4cout", "_ZSt5wcout", "_ZSt4clog",
                                        "_ZSt5wclog"};
#ifdef NDEBUG  // debug builds keep the asserts of the header-only libraries (nlohmann/json, glm)
  forbidden.insert(forbidden.end(), {"__assert_fail", "__assert_perror_fail"});
#endif
  const std::vector<std::string> imported = dynamic_symbols("--undefined-only");
  for (const std::string& name : imported)
    EXPECT_EQ(std::find(forbidden.begin(), forbidden.end(), name), forbidden.end()) << "libc2g2.so imports " << name;
  EXPECT_GT(imported.size(), 50u);
  EXPECT_NE(std::find(imported.begin(), imported.end(), "fopen"), imported.end()) << "the list holds the imports";
}

}  // namespace
