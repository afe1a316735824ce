// The background generation worker on the real default model with 3 s of
// speech-like sound made by the test, DDIM 5 steps on one thread.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "document/generation_worker.h"
#include "document/motion_data.h"
#include "../viewer_test_data.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

using Clock = std::chrono::steady_clock;
using test::ScratchFolder;


SamplerSettings fast_settings(uint64_t seed) { return SamplerSettings{Sampler::kDdim, 5, 0.0, seed}; }

std::string provenance(const MotionHandle& motion, const char* key) {
  const char* value = nullptr;
  check(c2g2_motion_provenance(motion.get(), key, &value), std::string("provenance ") + key);
  return value;
}

class GenerationWorkerTest : public test::DefaultModelTest {
 protected:
  void SetUp() override {
    DefaultModelTest::SetUp();
    if (IsSkipped()) return;
    speech_ = scratch_.file("speech_3s.wav");
    testing::write_speech_like_wav(speech_, 3.0);
    worker_ = std::make_unique<GenerationWorker>(model_);
    worker_->load_speech(speech_);
    document_.set_model(model_dir(), worker_->take_shape());
    document_.set_audio(speech_, worker_->take_shape());
  }

  // Polls like the UI does, once a few milliseconds, up to `limit`.
  GenerationResult wait_for_result(std::chrono::seconds limit = std::chrono::seconds(120)) {
    const auto deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      if (std::optional<GenerationResult> result = worker_->poll()) return std::move(*result);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "the job did not finish within " << limit.count() << " s";
    worker_.reset();  // cancels and joins, so later tests start clean
    return GenerationResult{};
  }

  // Generates a take and adds it to the document; returns its id.
  TakeId generate(uint64_t seed) {
    worker_->start(make_generate_job(document_, fast_settings(seed), nullptr, 1));
    GenerationResult result = wait_for_result();
    if (result.status != GenerationResult::Status::kFinished) {
      ADD_FAILURE() << "generation failed: " << result.error;
      return kNoTake;
    }
    return document_.add_take(result.take);
  }

  ScratchFolder scratch_;
  std::string speech_;
  std::unique_ptr<GenerationWorker> worker_;
  Document document_;
};


TEST_F(GenerationWorkerTest, GeneratesATakeAsLongAsTheSpeech) {
  // What an independent session makes of the same speech.
  SessionHandle reference = create_session(model_);
  check(c2g2_session_set_speech_file(reference.get(), speech_.c_str()), "reference speech");
  int64_t frames = 0, samples = 0;
  check(c2g2_session_take_frame_count(reference.get(), &frames), "reference frames");
  check(c2g2_session_speech_sample_count(reference.get(), &samples), "reference samples");
  EXPECT_EQ(samples, 3 * GenerationWorker::kSpeechSampleRate);
  EXPECT_EQ(worker_->take_shape().frames, frames);
  EXPECT_EQ(worker_->take_shape().pose_dim, 126);
  ASSERT_TRUE(worker_->speech_samples());
  EXPECT_EQ(static_cast<int64_t>(worker_->speech_samples()->size()), samples);
  EXPECT_EQ(worker_->speech_path(), speech_);

  EXPECT_FALSE(worker_->busy());
  worker_->start(make_generate_job(document_, fast_settings(7), nullptr, 1));
  EXPECT_TRUE(worker_->busy());
  EXPECT_THROW(worker_->start(make_generate_job(document_, fast_settings(8), nullptr, 1)), std::runtime_error);
  EXPECT_THROW(worker_->load_speech(speech_), std::runtime_error);
  const GenerationResult result = wait_for_result();
  EXPECT_FALSE(worker_->busy());
  ASSERT_EQ(result.status, GenerationResult::Status::kFinished) << result.error;
  EXPECT_EQ(motion_info(result.take.unit.get()).frames, frames);
  EXPECT_FALSE(result.take.real);  // no speaker reference chosen
  EXPECT_EQ(result.take.name, "Take 1");
  EXPECT_TRUE(result.take.settings == fast_settings(7));
  EXPECT_EQ(result.take.origin.kind, TakeOrigin::Kind::kGenerated);
  EXPECT_FLOAT_EQ(worker_->progress(), 1.0f);
  EXPECT_EQ(document_.add_take(result.take), 1);
  EXPECT_FALSE(worker_->poll());  // handed over once
}

TEST_F(GenerationWorkerTest, InbetweenKeepsTheFramesAwayFromTheInterval) {
  const TakeId source = generate(1);
  ASSERT_NE(source, kNoTake);
  const int64_t frames = document_.data().take_shape.frames;
  const int64_t begin = frames / 3, end = 2 * frames / 3;
  ASSERT_GE(begin - 4, 1);
  ASSERT_LT(end + 4, frames);
  worker_->start(make_inbetween_job(document_, source, begin, end, fast_settings(2), nullptr, 1));
  const GenerationResult result = wait_for_result();
  ASSERT_EQ(result.status, GenerationResult::Status::kFinished) << result.error;
  EXPECT_TRUE(result.take.origin == (TakeOrigin{TakeOrigin::Kind::kInbetween, source, begin, end}));
  EXPECT_EQ(result.take.name, "Take 1 in-between 1");

  const std::vector<float> kept = motion_dirs(document_.take(source).unit.get());
  const std::vector<float> made = motion_dirs(result.take.unit.get());
  ASSERT_EQ(kept.size(), made.size());
  const size_t pose_dim = static_cast<size_t>(document_.data().take_shape.pose_dim);
  bool interval_changed = false;
  for (int64_t frame = 0; frame < frames; ++frame) {
    const bool same = std::memcmp(&kept[frame * pose_dim], &made[frame * pose_dim], pose_dim * sizeof(float)) == 0;
    if (frame < begin - 4 || frame >= end + 4) EXPECT_TRUE(same) << "frame " << frame << " outside the interval changed";
    if (frame >= begin && frame < end) interval_changed = interval_changed || !same;
  }
  EXPECT_TRUE(interval_changed);
  EXPECT_NO_THROW(document_.add_take(result.take));
}

TEST_F(GenerationWorkerTest, CancelEndsALongJobPromptly) {
  const SamplerSettings slow{Sampler::kDdpm, 0, 0.0, 3};  // the pack's full 500-step schedule
  worker_->start(make_generate_job(document_, slow, nullptr, 1));
  const auto started = Clock::now();
  while (worker_->progress() == 0.0f && Clock::now() - started < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (worker_->progress() == 0.0f) {
    const std::optional<GenerationResult> early = worker_->poll();
    FAIL() << "the job never reported progress" << (early ? ": it ended early: " + early->error : "");
  }
  ASSERT_LT(worker_->progress(), 0.5f) << "the job is too fast to cancel";
  const auto cancelled_at = Clock::now();
  worker_->cancel();
  const GenerationResult result = wait_for_result(std::chrono::seconds(30));
  const double seconds = std::chrono::duration<double>(Clock::now() - cancelled_at).count();
  EXPECT_EQ(result.status, GenerationResult::Status::kCancelled) << result.error;
  EXPECT_LT(seconds, 2.0);
  EXPECT_FALSE(worker_->busy());

  // Neither that request nor one made while idle stops the next job.
  worker_->cancel();
  EXPECT_NE(generate(4), kNoTake);
}

TEST_F(GenerationWorkerTest, ACancelAfterTheLastStepDoesNotStopTheNextJob) {
  // A cancel that reaches the SDK when its run has no step left (or none in
  // flight) stops nothing later: the worker keeps its one session.
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    worker_->start(make_generate_job(document_, fast_settings(seed), nullptr, 1));
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (worker_->progress() < 1.0f && Clock::now() < deadline) std::this_thread::yield();
    worker_->cancel();
    const GenerationResult late = wait_for_result();
    EXPECT_NE(late.status, GenerationResult::Status::kFailed) << late.error;
    EXPECT_NE(generate(seed + 10), kNoTake) << "a late cancel stopped the next job";
  }
}

TEST_F(GenerationWorkerTest, RunsWithTheJobsOptionsAndTheSdkRefusesWhatTheModelDoesNot) {
  GenerationJob job = make_generate_job(document_, SamplerSettings{Sampler::kDdim, 3, 0.0, 21, 2.0}, nullptr, 1);
  worker_->start(job);
  const GenerationResult made = wait_for_result();
  ASSERT_EQ(made.status, GenerationResult::Status::kFinished) << made.error;
  EXPECT_EQ(provenance(made.take.unit, "seed"), "21");
  EXPECT_EQ(provenance(made.take.unit, "steps"), "3");
  EXPECT_EQ(std::stod(provenance(made.take.unit, "guidance_scale")), 2.0);

  job.settings.steps = 501;  // the document allows it; the default model's DDIM does not
  worker_->start(job);
  const GenerationResult refused = wait_for_result();
  ASSERT_EQ(refused.status, GenerationResult::Status::kFailed);
  EXPECT_NE(refused.error.find("DDIM takes 1 to 500 steps"), std::string::npos) << refused.error;
}

TEST_F(GenerationWorkerTest, DestroyingTheWorkerStopsItsJob) {
  const SamplerSettings slow{Sampler::kDdpm, 0, 0.0, 3};  // the pack's full 500-step schedule
  worker_->start(make_generate_job(document_, slow, nullptr, 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto before = Clock::now();
  worker_.reset();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - before).count(), 2.0);
}

TEST_F(GenerationWorkerTest, PinnedGeneratePassesThroughThePinnedPose) {
  const TakeId other = generate(5);
  ASSERT_NE(other, kNoTake);
  const int64_t pinned_frame = 10;
  // A pose from elsewhere in another take, so an unpinned run would not make it.
  document_.set_pin(pinned_frame, motion_pose(document_.take(other).unit.get(), 30));
  const Pose pin = document_.data().pins.at(pinned_frame);

  worker_->start(make_generate_job(document_, fast_settings(6), nullptr, 1));
  const GenerationResult pinned = wait_for_result();
  ASSERT_EQ(pinned.status, GenerationResult::Status::kFinished) << pinned.error;
  const Pose made = motion_pose(pinned.take.unit.get(), pinned_frame);
  ASSERT_EQ(made.size(), pin.size());
  for (size_t i = 0; i < pin.size(); ++i) EXPECT_NEAR(made[i], pin[i], 1e-4) << "float " << i;

  document_.clear_pins();
  worker_->start(make_generate_job(document_, fast_settings(6), nullptr, 1));
  const GenerationResult unpinned = wait_for_result();
  ASSERT_EQ(unpinned.status, GenerationResult::Status::kFinished) << unpinned.error;
  const Pose free_pose = motion_pose(unpinned.take.unit.get(), pinned_frame);
  double largest = 0.0;
  for (size_t i = 0; i < pin.size(); ++i) largest = std::max(largest, double(std::abs(free_pose[i] - pin[i])));
  EXPECT_GT(largest, 1e-2) << "the unpinned run makes the pinned pose anyway; the test shows nothing";
}

TEST_F(GenerationWorkerTest, MakesRealLengthOutputWithTheCharactersBones) {
  document_.set_speaker({SpeakerChoice::Kind::kCharacterBones, "", 0});
  EXPECT_THROW(make_generate_job(document_, fast_settings(1), nullptr, 1), std::runtime_error);
  worker_->start(make_generate_job(document_, fast_settings(1), load_character(""), 1));
  const GenerationResult result = wait_for_result();
  ASSERT_EQ(result.status, GenerationResult::Status::kFinished) << result.error;
  ASSERT_TRUE(result.take.real);
  const MotionInfo real = motion_info(result.take.real.get());
  EXPECT_EQ(real.representation, C2G2_REPRESENTATION_REAL_LENGTH);
  EXPECT_EQ(real.frames, document_.data().take_shape.frames);
  EXPECT_NO_THROW(document_.add_take(result.take));
}

TEST_F(GenerationWorkerTest, UsesAFrameOfARealLengthMotionAsTheSpeaker) {
  // Real-length output of one run becomes the reference of the next.
  document_.set_speaker({SpeakerChoice::Kind::kCharacterBones, "", 0});
  worker_->start(make_generate_job(document_, fast_settings(1), load_character(""), 1));
  const GenerationResult first = wait_for_result();
  ASSERT_EQ(first.status, GenerationResult::Status::kFinished) << first.error;
  ASSERT_TRUE(first.take.real);
  const std::string reference = scratch_.file("reference.c2m");
  check(c2g2_motion_write_file(first.take.real.get(), reference.c_str(), 0), "writing the reference");

  document_.set_speaker({SpeakerChoice::Kind::kMotionFrame, reference, 3});
  worker_->start(make_generate_job(document_, fast_settings(1), nullptr, 1));
  const GenerationResult second = wait_for_result();
  ASSERT_EQ(second.status, GenerationResult::Status::kFinished) << second.error;
  ASSERT_TRUE(second.take.real);
  EXPECT_EQ(motion_info(second.take.real.get()).frames, document_.data().take_shape.frames);
}

TEST_F(GenerationWorkerTest, ReportsAFailureNamingTheFile) {
  const std::string missing = scratch_.file("missing_profile.json");
  document_.set_speaker({SpeakerChoice::Kind::kProfile, missing, 0});
  worker_->start(make_generate_job(document_, fast_settings(1), nullptr, 1));
  const GenerationResult result = wait_for_result();
  ASSERT_EQ(result.status, GenerationResult::Status::kFailed);
  EXPECT_NE(result.error.find(missing), std::string::npos) << result.error;

  EXPECT_THROW(worker_->load_speech(scratch_.file("missing.wav")), std::runtime_error);
  // The worker still works, and a job brings its own speech back.
  document_.set_speaker({});
  EXPECT_NE(generate(2), kNoTake);
}

TEST_F(GenerationWorkerTest, RefusesJobsThatDoNotFitTheDocument) {
  EXPECT_THROW(make_generate_job(Document(), fast_settings(1), nullptr, 1), std::runtime_error);
  EXPECT_THROW(make_inbetween_job(document_, 4, 0, 5, fast_settings(1), nullptr, 1), std::runtime_error);
  const TakeId take = generate(1);
  ASSERT_NE(take, kNoTake);
  const int64_t frames = document_.data().take_shape.frames;
  EXPECT_THROW(make_inbetween_job(document_, take, 5, 5, fast_settings(1), nullptr, 1), std::runtime_error);
  EXPECT_THROW(make_inbetween_job(document_, take, 0, frames + 1, fast_settings(1), nullptr, 1), std::runtime_error);
  GenerationJob no_source = make_inbetween_job(document_, take, 0, 5, fast_settings(1), nullptr, 1);
  no_source.source_unit.reset();
  EXPECT_THROW(worker_->start(no_source), std::runtime_error);

  // The speech file changed under the document: the job says so.
  GenerationJob wrong_length = make_generate_job(document_, fast_settings(1), nullptr, 1);
  wrong_length.expected_frames = frames + 3;
  worker_->start(wrong_length);
  const GenerationResult result = wait_for_result();
  ASSERT_EQ(result.status, GenerationResult::Status::kFailed);
  EXPECT_NE(result.error.find("has the file changed"), std::string::npos) << result.error;
}

}  // namespace
}  // namespace c2g2::viewer
