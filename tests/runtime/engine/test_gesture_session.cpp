// GestureSession on the shipped model: the checks as options enter, the
// pack's defaults, cancel that stops only the run in flight, and a thread
// count that belongs to its session even when two sessions run at once.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "engine/gesture_session.h"

namespace c2g2 {
namespace {

// Two seconds of a voiced, syllable-like signal: one 34-frame window.
Waveform speech() {
  Waveform w;
  w.samples.resize(2 * kSpeechSampleRate);
  for (size_t i = 0; i < w.samples.size(); ++i) {
    const double t = static_cast<double>(i) / kSpeechSampleRate;
    const double envelope = 0.5 * (1.0 - std::cos(2.0 * M_PI * 4.0 * t));
    w.samples[i] = static_cast<float>(0.3 * envelope * std::sin(2.0 * M_PI * 180.0 * t));
  }
  return w;
}

class Session : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = GestureModel::load(C2G2_DEFAULT_MODEL_DIR); }
  static void TearDownTestSuite() { model_.reset(); }

  static std::unique_ptr<GestureSession> fast_session() {
    auto s = std::make_unique<GestureSession>(model_);
    s->set_speech(speech());
    s->set_sampler(SamplerKind::kDdim);
    s->set_steps(3);
    s->set_threads(1);  // spinning thread teams are slow on a loaded machine
    return s;
  }

  static std::shared_ptr<const GestureModel> model_;
};
std::shared_ptr<const GestureModel> Session::model_;

template <class Body>
void expect_refused(Body&& body, const std::string& words) {
  try {
    body();
    ADD_FAILURE() << "accepted; expected a refusal mentioning '" << words << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST_F(Session, RefusesBadOptionsAsTheyEnter) {
  GestureSession s(model_);
  expect_refused([&] { s.set_steps(-3); }, "steps");
  expect_refused([&] { s.set_guidance_scale(500.0); }, "guidance scale");
  expect_refused([&] { s.set_ddim_eta(2.0); }, "eta");
  expect_refused([&] { s.set_pin_radius(0); }, "pin radius");
  expect_refused([&] { s.set_threads(-2); }, "threads");
  expect_refused([&] { s.set_seed_poses(std::vector<float>(5, 0.0f)); }, "seed poses");
  expect_refused([&] { s.set_pin(3, std::vector<float>(7, 1.0f)); }, "the pin at frame 3");
  expect_refused([&] { s.generate(); }, "no speech");
  Waveform stereo_rate = speech();
  stereo_rate.sample_rate = 44100;
  expect_refused([&] { s.set_speech(stereo_rate); }, "16 kHz");
}

TEST_F(Session, KeepsPinsInFrameOrderAndChecksThemAgainstTheTake) {
  auto s = fast_session();
  const std::vector<float> pose(model_->manifest().pose_dim, 0.57735f);
  s->set_pin(20, pose);
  s->set_pin(5, pose);
  s->set_pin(20, pose);  // replaces
  EXPECT_EQ(s->pin_frames(), (std::vector<int64_t>{5, 20}));
  s->set_pin(500, pose);  // inside a motion's limits, outside this take
  expect_refused([&] { s->generate(); }, "the pin at frame 500 lies outside the take's 34 frames");
  s->remove_pin(500);
  expect_refused([&] { s->remove_pin(500); }, "has no pin");
  const GenerationResult r = s->generate();
  const int64_t width = model_->manifest().pose_dim;
  for (int64_t f : {5, 20})
    for (int64_t k = 0; k < width; ++k) EXPECT_FLOAT_EQ(r.unit.dirs[f * width + k], pose[k]) << "frame " << f;
}

TEST_F(Session, AnUnsetSessionSamplesWithThePacksDefaults) {
  GestureSession s(model_);
  s.set_speech(speech());
  s.set_steps(2);  // the pack's DDPM, re-spaced to two steps
  s.set_threads(1);
  const GenerationResult r = s.generate();
  EXPECT_EQ(r.unit.provenance.at("sampler"), model_->manifest().default_sampler);
  EXPECT_EQ(r.unit.provenance.at("seed"), std::to_string(model_->manifest().default_seed));
  EXPECT_EQ(r.unit.frames, 34);
}

TEST_F(Session, ARunsOwnSettingsReplaceTheStickyOnes) {
  auto s = fast_session();
  RunSettings run;
  run.sampler = SamplerKind::kDdim;
  run.steps = 2;
  run.seed = 5;
  run.threads = 1;
  const GenerationResult a = s->generate(&run);
  EXPECT_EQ(a.unit.provenance.at("steps"), "2");
  EXPECT_EQ(a.unit.provenance.at("seed"), "5");
  EXPECT_EQ(s->generate().unit.provenance.at("steps"), "3") << "the sticky settings are untouched";
  EXPECT_EQ(s->generate(&run).unit.dirs, a.unit.dirs) << "same settings, same motion";
}

TEST_F(Session, ACancelBetweenRunsDoesNotStopTheNextRun) {
  auto s = fast_session();
  s->cancel();  // before any run
  EXPECT_NO_THROW(s->generate());
  s->cancel();  // after a run
  EXPECT_NO_THROW(s->generate());
}

TEST_F(Session, ACancelInFlightStopsThatRunOnly) {
  auto s = fast_session();
  int64_t steps_after_cancel = 0;
  bool cancelled = false;
  const RunProgress progress = [&](int64_t done, int64_t) {
    if (cancelled) ++steps_after_cancel;
    if (done == 1 && !cancelled) {
      std::thread other([&] { s->cancel(); });  // from another thread
      other.join();
      cancelled = true;
    }
    return true;
  };
  try {
    s->generate(nullptr, progress);
    ADD_FAILURE() << "the cancelled run finished";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kCancelled);
  }
  EXPECT_LE(steps_after_cancel, 1);
  EXPECT_NO_THROW(s->generate()) << "the next run is not cancelled";
}

// Both runs wait at their first step until the other has reached its own, so
// they are in flight together; each records the count its thread computes with.
TEST_F(Session, TwoSessionsGeneratingAtOnceEachUseTheirOwnThreadCount) {
  auto one = fast_session(), two = fast_session();
  one->set_threads(1);
  two->set_threads(2);
  std::mutex mutex;
  std::condition_variable both_started;
  int started = 0;
  auto observe = [&](std::vector<int>& seen) {
    return [&](int64_t done, int64_t) {
      seen.push_back(compute_threads());
      if (done == 0) {
        std::unique_lock<std::mutex> lock(mutex);
        ++started;
        both_started.notify_all();
        both_started.wait_for(lock, std::chrono::seconds(30), [&] { return started == 2; });
      }
      return true;
    };
  };
  std::vector<int> seen_one, seen_two;
  int after_one = 0, after_two = 0;
  std::thread a([&] {
    const int before = compute_threads();
    one->generate(nullptr, observe(seen_one));
    after_one = compute_threads() - before;
  });
  std::thread b([&] {
    const int before = compute_threads();
    two->generate(nullptr, observe(seen_two));
    after_two = compute_threads() - before;
  });
  a.join();
  b.join();
  EXPECT_EQ(started, 2);
  ASSERT_FALSE(seen_one.empty());
  ASSERT_FALSE(seen_two.empty());
  for (int n : seen_one) EXPECT_EQ(n, 1);
  for (int n : seen_two) EXPECT_EQ(n, 2);
  EXPECT_EQ(after_one, 0) << "a run gives its thread its own count back";
  EXPECT_EQ(after_two, 0);
}

}  // namespace
}  // namespace c2g2
