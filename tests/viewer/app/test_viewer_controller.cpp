// The viewer's controller on the real default model and 5 s of speech-like
// sound made by the test: generate, in-between a selection, undo/redo,
// keyframe pins, the speaker choice, the precision asked for, the timeline's
// view of the document, export and sessions, live mode. No GL, no ../shared
// needed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <thread>

#include "app/viewer_controller.h"
#include "document/motion_data.h"
#include "viewer_app_test_support.h"

namespace c2g2::viewer {
namespace {

using testing::default_model_dir;
using testing::ExportedAnimation;
using testing::ExportedMarker;
using testing::read_exported_animation;
using testing::fresh_dir;

class ViewerControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    speech_ = testing::speech_like_wav(fresh_dir(std::string("controller_speech_") +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name()),
                                       5.0);
    controller_ = std::make_unique<ViewerController>(1);
    controller_->open_model(default_model_dir());
    controller_->open_audio(speech_);
    controller_->settings.sampler = Sampler::kDdim;
    controller_->settings.steps = 5;
    controller_->settings.seed = 3;
  }
  const Take& current() const { return controller_->document().take(controller_->document().data().current_take); }
  void generate() {
    controller_->generate();
    ASSERT_FALSE(controller_->wait()) << controller_->status();
  }
  std::string speech_;
  std::unique_ptr<ViewerController> controller_;
};

float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  float worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

TEST_F(ViewerControllerTest, GeneratesAndInbetweensASelectionIntoANewTake) {
  ASSERT_GE(controller_->frame_count(), 94);  // three windows
  ASSERT_NE(controller_->waveform(), nullptr);
  EXPECT_FALSE(controller_->onset_frames().empty()) << "speech has onsets";
  generate();
  const Take first = current();
  EXPECT_EQ(first.name, "Take 1");
  controller_->view.selection = {40, 70};
  controller_->settings.seed = 4;
  controller_->inbetween_selection();
  ASSERT_FALSE(controller_->wait()) << controller_->status();
  const Take& second = current();
  EXPECT_EQ(second.origin.kind, TakeOrigin::Kind::kInbetween);
  EXPECT_EQ(second.origin.source, first.id);
  const int64_t width = controller_->document().data().take_shape.pose_dim;
  for (int64_t f = 0; f < controller_->frame_count(); ++f) {
    const bool same = motion_pose(first.unit.get(), f) == motion_pose(second.unit.get(), f);
    if (f < 36 || f >= 74) EXPECT_TRUE(same) << "frame " << f << " outside the interval changed";
    if (f >= 40 && f < 70) EXPECT_FALSE(same) << "frame " << f << " inside was not regenerated";
  }
  EXPECT_GT(width, 0);
  // The timeline sees both takes, the second with its edited interval.
  const TimelineInput in = controller_->timeline_input();
  ASSERT_EQ(in.takes.size(), 2u);
  EXPECT_EQ(in.current_take, 1);
  ASSERT_EQ(in.takes[1].edited_intervals.size(), 1u);
  EXPECT_EQ(in.takes[1].edited_intervals[0], (FrameInterval{40, 70}));
  // Undo drops the in-between, redo brings it back.
  controller_->undo();
  EXPECT_EQ(controller_->document().data().takes.size(), 1u);
  controller_->redo();
  EXPECT_EQ(controller_->document().data().takes.size(), 2u);
}

// What c2g2_kernel_precision says a run asking for `requested` computes in
// here, as a motion's provenance names it.
std::string kernel_precision_word(int32_t requested) {
  int32_t used = C2G2_PRECISION_FP32;
  EXPECT_EQ(c2g2_kernel_precision(requested, &used), C2G2_OK);
  return used == C2G2_PRECISION_BF16 ? "bf16" : "fp32";
}

TEST_F(ViewerControllerTest, EveryRunComputesInThePrecisionAskedForWhereThisMachineHasIt) {
  controller_->settings.precision = Precision::kFp32;
  generate();
  const Take fp32 = current();
  EXPECT_EQ(fp32.settings.precision, Precision::kFp32);
  EXPECT_EQ(motion_provenance(fp32.unit.get(), "precision"), std::string("fp32"));

  // bf16 where the CPU has AVX-512 bf16 or AMX, else fp32: the same seed
  // and speech then give another motion exactly when bf16 ran.
  const std::string bf16_runs = kernel_precision_word(C2G2_PRECISION_BF16);
  controller_->settings.precision = Precision::kBf16;
  generate();
  const Take bf16 = current();
  EXPECT_EQ(bf16.settings.precision, Precision::kBf16);
  EXPECT_EQ(motion_provenance(bf16.unit.get(), "precision"), bf16_runs);
  EXPECT_EQ(motion_dirs(bf16.unit.get()) != motion_dirs(fp32.unit.get()), bf16_runs == "bf16");

  // An in-between of the fp32 take runs in the precision asked for, too.
  controller_->set_current_take(fp32.id);
  controller_->view.selection = {40, 70};
  controller_->inbetween_selection();
  ASSERT_FALSE(controller_->wait()) << controller_->status();
  EXPECT_EQ(current().origin.source, fp32.id);
  EXPECT_EQ(current().settings.precision, Precision::kBf16);
  EXPECT_EQ(motion_provenance(current().unit.get(), "precision"), bf16_runs);

  // The default follows $C2G2_PRECISION, else fp32.
  controller_->settings.precision = Precision::kDefault;
  generate();
  EXPECT_EQ(current().settings.precision, Precision::kDefault);
  EXPECT_EQ(motion_provenance(current().unit.get(), "precision"), kernel_precision_word(C2G2_PRECISION_DEFAULT));
}

TEST_F(ViewerControllerTest, APinnedTakePassesThroughThePinnedPose) {
  generate();
  const TakeId first = current().id;
  const Pose pose = motion_pose(current().unit.get(), 12);
  controller_->pin_take_pose(60, first, 12);
  EXPECT_EQ(controller_->timeline_input().pin_frames, std::vector<int64_t>{60});
  generate();
  EXPECT_LT(max_difference(motion_pose(current().unit.get(), 60), pose), 1e-4f);
  controller_->move_pin(60, 65);
  controller_->remove_pin(65);
  EXPECT_TRUE(controller_->document().data().pins.empty());
  EXPECT_THROW(controller_->remove_pin(65), std::runtime_error);
}

TEST_F(ViewerControllerTest, TheOpenModelsLimitsAreOfferedAndARunRefusesWhatExceedsThem) {
  EXPECT_FALSE(ViewerController(1).option_limits()) << "no model, no limits";
  ASSERT_TRUE(controller_->option_limits());
  const c2g2_option_limits limits = *controller_->option_limits();
  EXPECT_EQ(limits.max_ddim_steps, 500);  // models/default's schedule
  EXPECT_EQ(limits.default_pin_radius, 8);
  EXPECT_EQ(controller_->document().data().pin_radius, 0) << "the model's default until changed";

  // The document takes what its format allows; the SDK names the model's limit.
  controller_->set_pin_radius(limits.max_pin_radius + 1);
  controller_->generate();
  std::optional<std::string> error = controller_->wait();
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("pin radius"), std::string::npos) << *error;
  controller_->undo();
  controller_->settings.steps = limits.max_ddim_steps + 1;
  controller_->generate();
  error = controller_->wait();
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("DDIM takes 1 to 500 steps"), std::string::npos) << *error;
  EXPECT_TRUE(controller_->document().data().takes.empty());
  controller_->settings.steps = 5;
  generate();
  EXPECT_EQ(controller_->document().data().takes.size(), 1u);
}

TEST_F(ViewerControllerTest, TheCharactersBoneLengthsGiveRealLengthOutput) {
  SpeakerChoice speaker;
  speaker.kind = SpeakerChoice::Kind::kCharacterBones;
  controller_->set_speaker(speaker);
  generate();
  ASSERT_TRUE(current().real) << "no real-length motion with a speaker chosen";
  controller_->view.real_length = true;
  controller_->view.layout = ViewportLayout::kSideBySide;
  controller_->seek(1.0);
  const ViewportScene scene = controller_->viewport_scene();
  EXPECT_FALSE(scene.character_pose.empty());
  EXPECT_FALSE(scene.stick_figure.empty());
  EXPECT_EQ(scene.layout, ViewportLayout::kSideBySide);
}

TEST_F(ViewerControllerTest, ExportsAndSessionsRoundTrip) {
  generate();
  const std::string dir = fresh_dir("controller_session");
  controller_->export_take(current().id, dir + "/take.glb");
  controller_->export_take(current().id, dir + "/take.c2m");
  EXPECT_TRUE(std::filesystem::exists(dir + "/take.glb"));
  // The take's strokes and the speech's onsets go with the animation, by time.
  const ExportedAnimation exported = read_exported_animation(dir + "/take.glb", current().name);
  std::set<std::string> kinds;
  double previous = -1.0;
  for (const ExportedMarker& marker : exported.markers) {
    kinds.insert(marker.kind);
    EXPECT_GE(marker.time, previous);
    previous = marker.time;
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"speech_onset", "stroke"}));
  EXPECT_LE(previous, double(exported.frames) / 15.0);
  EXPECT_THROW(controller_->export_take(current().id, dir + "/take.txt"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/take.txt"));
  controller_->save_session(dir + "/session.json");
  EXPECT_FALSE(controller_->history().is_modified());

  ViewerController reopened(1);
  reopened.load_session(dir + "/session.json");
  // The same takes; the paths come back resolved against the session's folder.
  const DocumentData& a = reopened.document().data();
  const DocumentData& b = controller_->document().data();
  EXPECT_EQ(a.takes, b.takes);
  EXPECT_EQ(a.current_take, b.current_take);
  EXPECT_TRUE(std::filesystem::equivalent(a.audio_path, b.audio_path)) << a.audio_path << " vs " << b.audio_path;
  EXPECT_EQ(reopened.frame_count(), controller_->frame_count());
  const Document loaded = reopened.document();
  EXPECT_THROW(reopened.load_session(dir + "/missing.json"), std::runtime_error);
  EXPECT_EQ(reopened.document(), loaded) << "a failed load changed the document";
}

TEST_F(ViewerControllerTest, BadSourcesAreRefusedAndChangeNothing) {
  generate();
  const Document before = controller_->document();
  try {
    controller_->open_audio("/nonexistent/speech.wav");
    FAIL() << "opened a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/speech.wav"), std::string::npos) << e.what();
  }
  EXPECT_THROW(controller_->open_character("/nonexistent/hero.glb"), std::runtime_error);
  EXPECT_THROW(controller_->open_model("/nonexistent/pack"), std::runtime_error);
  EXPECT_EQ(controller_->document(), before);
  controller_->view.selection = {};
  EXPECT_THROW(controller_->inbetween_selection(), std::runtime_error);
}

// Polls like the UI, once a frame, until live playback has played the line;
// checks on the way that the playhead trails the spoken speech by the delay
// and that the viewport shows the stream's poses once there are any.
void play_live_line(ViewerController& c) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool posed = false;
  while (c.live_playing() && std::chrono::steady_clock::now() < deadline) {
    ASSERT_FALSE(c.update()) << c.status();
    if (!c.live_playing()) break;
    const LivePlayback& live = *c.live();
    EXPECT_LE(c.view.playhead_seconds, std::max(0.0, live.progress().clock_seconds - live.delay_seconds()) + 1e-9);
    const TimelineInput timeline = c.timeline_input();
    EXPECT_TRUE(timeline.live.shown);
    EXPECT_EQ(timeline.lane_count(), int(timeline.takes.size()) + 1);
    if (live.progress().frames_ready > 0 && c.view.playhead_seconds > 0) posed |= !c.viewport_scene().character_pose.empty();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(c.live_playing()) << "the line did not play out within 60 s";
  EXPECT_TRUE(posed) << "the viewport never showed a streamed pose";
}

TEST_F(ViewerControllerTest, LiveModeStreamsTheSpeechIntoAnUndoableTake) {
  generate();
  controller_->settings.precision = Precision::kFp32;  // the stream's too
  controller_->live_settings.speed = 8.0;
  controller_->live_settings.hop_frames = 3;
  controller_->start_live();
  EXPECT_THROW(controller_->start_live(), std::runtime_error);  // one line at a time
  play_live_line(*controller_);
  ASSERT_NE(controller_->live(), nullptr) << controller_->status();

  const Take& take = current();
  EXPECT_EQ(take.name, "Live 1");
  EXPECT_EQ(take.id, controller_->live_take());
  EXPECT_EQ(motion_info(take.unit.get()).frames, controller_->frame_count());
  EXPECT_EQ(take.settings.steps, 10);
  EXPECT_EQ(take.settings.seed, 3u);  // the sampler settings' seed and precision
  EXPECT_EQ(take.settings.precision, Precision::kFp32);
  EXPECT_EQ(controller_->live()->job().settings().precision, Precision::kFp32);
  const LiveStreamProgress& p = controller_->live()->progress();
  EXPECT_EQ(p.frames_ready, controller_->live()->job().line_frames());
  const TimelineInput timeline = controller_->timeline_input();
  EXPECT_EQ(timeline.live.frames_ready, p.frames_ready);
  EXPECT_EQ(timeline.live.stroke_seconds, p.strokes);
  EXPECT_EQ(timeline.live.onset_seconds, p.onsets);
  EXPECT_DOUBLE_EQ(timeline.live.received_seconds, 5.0);
  EXPECT_NEAR(controller_->view.playhead_seconds, 5.0, 1e-9);  // played to the end of the line

  controller_->undo();
  EXPECT_EQ(controller_->document().data().takes.size(), 1u);
  EXPECT_EQ(current().name, "Take 1");
}

TEST_F(ViewerControllerTest, ALiveLineStoppedEarlyLeavesNoTake) {
  controller_->start_live();  // real time: 5 s
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(controller_->update());
  EXPECT_TRUE(controller_->live_playing());
  controller_->stop_live();
  EXPECT_FALSE(controller_->live_playing());
  EXPECT_EQ(controller_->live(), nullptr);
  EXPECT_TRUE(controller_->document().data().takes.empty());
  // Settings the stream refuses: its message, and nothing running.
  controller_->live_settings.steps = 1000000;
  EXPECT_THROW(controller_->start_live(), std::runtime_error);
  EXPECT_FALSE(controller_->live_playing());
}

}  // namespace
}  // namespace c2g2::viewer
