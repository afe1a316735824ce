// Streams on the shipped model: the motion depends on the speech and the
// options only (not on chunk sizes, threads or the worker), poses come at the
// planned latency, joins stay close to offline motion's roughness, silence rests,
// reads of the future are refused, and a worker stops at once; with a speaker
// reference, real-length frames of the reference's bone lengths along the
// stream's directions, as deterministic as the directions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "audio/onset_detection.h"
#include "audio/speech_audio.h"
#include "core/error.h"
#include "core/percentile.h"
#include "model/model_pack.h"
#include "motion/dir_vec.h"
#include "motion/frame_steps.h"
#include "motion/motion_beats.h"
#include "spoken_speech.h"
#include "stream/gesture_stream.h"
#include "test_data.h"

namespace c2g2 {
namespace {

class Stream : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = GestureModel::load(C2G2_DEFAULT_MODEL_DIR);
    speech_ = new Waveform(load_speech(test::spoken_wav(test::kLongerSentence)).waveform);
  }
  static void TearDownTestSuite() {
    model_.reset();
    delete speech_;
  }

  // The lowest latency and few steps, for speed; the join test uses the defaults.
  static StreamOptions options(double lookahead = 0.0) {
    StreamOptions o;
    o.lookahead_seconds = lookahead;
    o.steps = 4;
    o.threads = 1;
    return o;
  }

  // Pushes the speech in chunks of `chunk` samples, processing after each,
  // ends it and returns every frame (unit direction vectors).
  // Per frame, the mean angle of the bones from the dataset's mean pose.
  std::vector<double> angles_from_mean(const std::vector<float>& motion) const {
    const std::vector<float>& mean = model_->manifest().mean_dir_vec;
    const int64_t d = int64_t(mean.size()), frames = int64_t(motion.size()) / d;
    std::vector<double> angles(static_cast<size_t>(frames));
    for (int64_t f = 0; f < frames; ++f) {
      std::vector<float> pair(motion.begin() + f * d, motion.begin() + (f + 1) * d);
      pair.insert(pair.end(), mean.begin(), mean.end());
      angles[size_t(f)] = frame_step_degrees(pair.data(), 2, d)[0];
    }
    return angles;
  }

  static std::vector<float> stream_all(GestureStream& stream, const Waveform& speech, int64_t chunk) {
    for (int64_t at = 0; at < speech.size(); at += chunk) {
      stream.push(speech.samples.data() + at, std::min(chunk, speech.size() - at), kSpeechSampleRate, 1);
      stream.process();
    }
    stream.end_speech();
    stream.process();
    return read_all(stream);
  }

  // The whole speech at once, every hop computed.
  static void speak_all(GestureStream& stream) {
    stream.push(speech_->samples.data(), speech_->size(), kSpeechSampleRate, 1);
    stream.end_speech();
    stream.process();
  }

  static std::vector<float> read_all(const GestureStream& stream) {
    const int64_t frames = stream.frames_ready();
    std::vector<float> out(size_t(frames * stream.pose_dim()));
    for (int64_t f = 0; f < frames; ++f) stream.read_frame(f, out.data() + f * stream.pose_dim());
    return out;
  }

  // Every real-length frame readable.
  static std::vector<float> read_all_real(const GestureStream& stream) {
    const int64_t frames = stream.frames_ready();
    std::vector<float> out(size_t(frames * stream.pose_dim()));
    for (int64_t f = 0; f < frames; ++f) stream.read_frame_real(f, out.data() + f * stream.pose_dim());
    return out;
  }

  static std::shared_ptr<const GestureModel> model_;
  static Waveform* speech_;
};
std::shared_ptr<const GestureModel> Stream::model_;
Waveform* Stream::speech_ = nullptr;

int64_t frames_of(const Waveform& speech) { return (speech.size() * 15 + 15999) / 16000; }

// A speaker of the shipped skeleton, 5 % taller than its bone table.
SpeakerProfile speaker() {
  SpeakerProfile p;
  p.name = "speaker";
  p.skeleton = SkeletonKind::kTedExpressive;
  p.bone_vectors = test::speaker_reference_frame();
  return p;
}

// Per frame and bone, the log of the bone's length over the reference's.
std::vector<double> log_length_ratios(const std::vector<float>& real, const std::vector<float>& reference) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedExpressive);
  const std::vector<float> lengths = bone_lengths_of(spec, real.data(), int64_t(real.size() / reference.size()));
  const std::vector<float> wanted = bone_lengths_of(spec, reference.data(), 1);
  std::vector<double> ratios;
  for (size_t i = 0; i < lengths.size(); ++i)
    ratios.push_back(std::log(double(lengths[i]) / wanted[i % wanted.size()]));
  return ratios;
}

// Per frame and bone, the angle in degrees between the two motions' bone vectors.
std::vector<double> bone_angles(const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<double> angles;
  for (size_t i = 0; i + 2 < a.size(); i += 3) {
    double dot = 0, na = 0, nb = 0;
    for (size_t k = 0; k < 3; ++k) {
      dot += double(a[i + k]) * b[i + k];
      na += double(a[i + k]) * a[i + k];
      nb += double(b[i + k]) * b[i + k];
    }
    angles.push_back(std::acos(std::clamp(dot / std::sqrt(na * nb), -1.0, 1.0)) * 180 / M_PI);
  }
  return angles;
}

double largest_magnitude(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST_F(Stream, GivesTheSameMotionWhateverTheChunks) {
  GestureStream a(model_, options()), b(model_, options()), c(model_, options());
  const std::vector<float> small = stream_all(a, *speech_, 320);    // 20 ms
  const std::vector<float> large = stream_all(b, *speech_, 5333);   // 333 ms
  const std::vector<float> whole = stream_all(c, *speech_, speech_->size());
  EXPECT_EQ(int64_t(small.size()), frames_of(*speech_) * a.pose_dim());
  EXPECT_EQ(small, large);
  EXPECT_EQ(small, whole);
  EXPECT_TRUE(a.finished());
}

TEST_F(Stream, WorkerThreadGivesTheSameMotionAsProcess) {
  GestureStream host(model_, options(0.4)), worker(model_, options(0.4));
  const std::vector<float> expected = stream_all(host, *speech_, 640);
  worker.start_worker();
  for (int64_t at = 0; at < speech_->size(); at += 640)
    worker.push(speech_->samples.data() + at, std::min<int64_t>(640, speech_->size() - at), kSpeechSampleRate, 1);
  worker.end_speech();
  while (!worker.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(read_all(worker), expected);
  try {
    worker.process();
    ADD_FAILURE() << "process ran beside the worker";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("worker"), std::string::npos);
  }
}

TEST_F(Stream, PosesAreReadyOnceTheLookaheadPastThemIsHeard) {
  for (const double lookahead : {0.0, 0.5}) {
    GestureStream stream(model_, options(lookahead));
    const StreamPlan& plan = stream.plan();
    // A hop waits for the look-ahead past its first frame's start, and for its own frames.
    const auto due = [&](int64_t first) {
      return std::max(first * 16000 / 15 + plan.lookahead_samples, (first + plan.hop_frames) * 16000 / 15);
    };
    for (int64_t at = 0; at + 800 <= speech_->size(); at += 800) {
      stream.push(speech_->samples.data() + at, 800, kSpeechSampleRate, 1);
      const int64_t ready = stream.process(), heard = at + 800;
      if (ready > 0) EXPECT_LE(due(ready - plan.hop_frames), heard) << "at " << at << ", lookahead " << lookahead;
      EXPECT_GT(due(ready), heard) << "at " << at << ", lookahead " << lookahead;
      EXPECT_EQ(ready % plan.hop_frames, 0);
    }
  }
}

TEST_F(Stream, ReadsAtThePlaybackDelayBehindTheSpeechFindTheirPoses) {
  for (const double lookahead : {0.0, 0.5}) {
    GestureStream stream(model_, options(lookahead));
    // The first hop on silence, run at creation, started the measure.
    const double frame = 1.0 / 15, at_creation = stream.playback_delay_seconds();
    EXPECT_GT(at_creation, stream.plan().latency_seconds() + frame);
    // Hops computed as each 20 ms chunk arrives take no speech time, so a
    // read this far behind the speech received must find its pose every time.
    std::vector<float> pose(size_t(stream.pose_dim()));
    int64_t reads = 0;
    for (int64_t at = 0; at < speech_->size(); at += 320) {
      stream.push(speech_->samples.data() + at, std::min<int64_t>(320, speech_->size() - at), kSpeechSampleRate, 1);
      stream.process();
      const double behind = double(std::min<int64_t>(at + 320, speech_->size())) / kSpeechSampleRate -
                            (stream.plan().latency_seconds() + frame);
      if (behind < 0) continue;
      EXPECT_NO_THROW(stream.read_time(behind, pose.data())) << "lookahead " << lookahead << ", at " << at;
      ++reads;
    }
    EXPECT_GT(reads, 30);
    // The slowest hop is at least the mean hop, and the measure only grows.
    const StreamStats stats = stream.stats();
    ASSERT_GT(stats.hops, 0);
    EXPECT_GE(stream.playback_delay_seconds(),
              stream.plan().latency_seconds() + frame + stats.compute_seconds / double(stats.hops));
    EXPECT_GE(stream.playback_delay_seconds(), at_creation);
  }
}

TEST_F(Stream, StreamsProcessedTogetherGiveTheMotionEachGivesAlone) {
  // Three characters: two that sample alike (one batch, different seeds and
  // speech), one with other steps (a batch of its own), pushed in step.
  StreamOptions other = options(0.2);
  other.steps = 3;
  StreamOptions seeded = options(0.2);
  seeded.seed = 7;
  const Waveform second = load_speech(test::spoken_wav(test::kShortSentence)).waveform;
  const std::vector<const Waveform*> speeches = {speech_, &second, speech_};
  const std::vector<StreamOptions> settings = {options(0.2), seeded, other};
  std::vector<std::unique_ptr<GestureStream>> alone, together;
  for (const StreamOptions& o : settings) {
    alone.push_back(std::make_unique<GestureStream>(model_, o));
    together.push_back(std::make_unique<GestureStream>(model_, o));
  }
  std::vector<GestureStream*> all;
  for (auto& s : together) all.push_back(s.get());
  int64_t hops = 0;
  for (int64_t at = 0; at < speech_->size(); at += 640) {
    for (size_t i = 0; i < all.size(); ++i) {
      const Waveform& w = *speeches[i];
      if (at < w.size()) {
        all[i]->push(w.samples.data() + at, std::min<int64_t>(640, w.size() - at), kSpeechSampleRate, 1);
        if (at + 640 >= w.size()) all[i]->end_speech();
      }
    }
    hops += GestureStream::process_together(all);
  }
  for (GestureStream* s : all) EXPECT_TRUE(s->finished());
  int64_t expected_hops = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    const std::vector<float> expected = stream_all(*alone[i], *speeches[i], speeches[i]->size());
    EXPECT_EQ(read_all(*all[i]), expected) << "stream " << i;
    expected_hops += all[i]->stats().hops;
  }
  EXPECT_EQ(hops, expected_hops);
  EXPECT_NE(read_all(*all[0]), read_all(*all[1]));

  // A stream listed twice, or one with a worker, is refused.
  EXPECT_THROW(GestureStream::process_together({all[0], all[0]}), Error);
  all[2]->start_worker();
  try {
    GestureStream::process_together(all);
    ADD_FAILURE() << "a stream with a worker was processed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("worker"), std::string::npos);
  }
}

TEST_F(Stream, JoinsStayWithinTheRoughestStepsOfTheSameSpeechOffline) {
  StreamOptions defaults;
  defaults.threads = 1;
  GestureStream stream(model_, defaults);
  const std::vector<float> streamed = stream_all(stream, *speech_, 320);
  const int64_t d = stream.pose_dim(), frames = int64_t(streamed.size()) / d;
  GenerationOptions offline_options;
  offline_options.sampler = SamplerKind::kDdim;
  offline_options.steps = stream.plan().generation.steps;
  offline_options.threads = 1;
  const GenerationResult offline = generate(*model_, *speech_, offline_options);
  const double offline_p99 = percentile(frame_step_degrees(offline.unit.dirs.data(), offline.unit.frames, d), 99);
  const std::vector<double> steps = frame_step_degrees(streamed.data(), frames, d);
  double join_max = 0;
  for (int64_t f = stream.plan().hop_frames; f < frames; f += stream.plan().hop_frames)
    join_max = std::max(join_max, steps[size_t(f - 1)]);
  std::printf("join max %.2f deg, offline p99 %.2f deg, streamed p99 %.2f deg\n", join_max, offline_p99,
              percentile(steps, 99));
  EXPECT_LE(join_max, offline_p99);
}

TEST_F(Stream, SilenceGivesRestingMotionThatNeitherFreezesNorDrifts) {
  GestureStream stream(model_, options());
  const std::vector<float> silence(size_t(20 * kSpeechSampleRate), 0.0f);
  const std::vector<float> motion = stream_all(stream, Waveform{silence}, 1600);
  const int64_t d = stream.pose_dim(), frames = int64_t(motion.size()) / d;
  ASSERT_EQ(frames, 300);
  const std::vector<double> from_mean = angles_from_mean(motion);
  const double early = *std::max_element(from_mean.begin(), from_mean.begin() + 75);
  const double late = *std::max_element(from_mean.end() - 75, from_mean.end());
  std::printf("silence: %.1f deg from the mean pose in the first 5 s, %.1f in the last 5 s\n", early, late);
  EXPECT_LT(late, early + 10.0);  // no drift away from rest
  const std::vector<double> steps = frame_step_degrees(motion.data(), frames, d);
  EXPECT_GT(percentile(steps, 50), 0.01);  // not frozen
}

TEST_F(Stream, StartsAtRestAndRestsInTheSilencesAroundSpeech) {
  // 1 s of silence, the speech, 2 s of silence, the speech again, 2 s of silence.
  const auto silence = [](double seconds) { return std::vector<float>(size_t(seconds * kSpeechSampleRate), 0.0f); };
  std::vector<float> line = silence(1);
  for (const std::vector<float>& part : {speech_->samples, silence(2), speech_->samples, silence(2)})
    line.insert(line.end(), part.begin(), part.end());
  StreamOptions defaults;
  defaults.threads = 1;
  GestureStream stream(model_, defaults);
  const std::vector<float> motion = stream_all(stream, Waveform{line}, 320);
  const int64_t d = stream.pose_dim(), frames = int64_t(motion.size()) / d;
  const std::vector<double> from_mean = angles_from_mean(motion), steps = frame_step_degrees(motion.data(), frames, d);
  const int64_t speech_frames = speech_->size() * 15 / 16000, first_gap = 15 + speech_frames + 8;
  const auto span = [](const std::vector<double>& v, int64_t from, int64_t to) {
    return std::vector<double>(v.begin() + from, v.begin() + to);
  };
  // Motion (the median step) and distance from the mean pose, while speaking and in the silences.
  const auto motion_in = [&](int64_t from, int64_t count) { return percentile(span(steps, from, from + count), 50); };
  const auto away_in = [&](int64_t from, int64_t count) { return percentile(span(from_mean, from, from + count), 50); };
  const int64_t after = frames - 15;
  std::printf("median step: speaking %.2f deg, between %.2f, after %.2f; from the mean pose: frame 0 %.1f deg, "
              "speaking %.1f, between %.1f, after %.1f\n",
              motion_in(15, speech_frames), motion_in(first_gap, 15), motion_in(after, 14), from_mean[0],
              away_in(15, speech_frames), away_in(first_gap, 15), away_in(after, 15));
  EXPECT_LT(from_mean[0], 0.4 * away_in(15, speech_frames));  // the first frame blends out of the rest pose
  for (const int64_t quiet : {first_gap, after}) {
    EXPECT_LT(motion_in(quiet, 14), motion_in(15, speech_frames)) << "frame " << quiet;  // calmer than speech,
    EXPECT_GT(motion_in(quiet, 14), 0.01) << "frame " << quiet;                         // not frozen,
    EXPECT_LT(away_in(quiet, 15), away_in(15, speech_frames) + 10) << "frame " << quiet;  // and not drifting off
  }
  // Into and out of the speech without a jump: within the roughest steps of the same line offline.
  GenerationOptions offline_options;
  offline_options.sampler = SamplerKind::kDdim;
  offline_options.steps = stream.plan().generation.steps;
  offline_options.threads = 1;
  const GenerationResult offline = generate(*model_, Waveform{line}, offline_options);
  double roughest = 0;
  for (const int64_t edge : {int64_t(15), 15 + speech_frames, frames - 30 - speech_frames, frames - 30})
    for (int64_t f = edge - 4; f < edge + 4; ++f) roughest = std::max(roughest, steps[size_t(f)]);
  EXPECT_LE(roughest, percentile(frame_step_degrees(offline.unit.dirs.data(), offline.unit.frames, d), 99));
}

TEST_F(Stream, RefusesReadsOfTheFutureAndOfDroppedFrames) {
  StreamOptions o = options();
  o.history_seconds = 3;
  GestureStream stream(model_, o);
  speak_all(stream);
  const int64_t ready = stream.frames_ready();
  std::vector<float> pose(size_t(stream.pose_dim()));
  try {
    stream.read_frame(ready, pose.data());
    ADD_FAILURE() << "read a frame not made yet";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotReady);
    EXPECT_NE(std::string(e.what()).find("frame " + std::to_string(ready) + " is not ready yet"), std::string::npos)
        << e.what();
  }
  EXPECT_GT(stream.first_kept_frame(), 0);
  EXPECT_EQ(stream.first_kept_frame(), ready - 45);
  try {
    stream.read_frame(0, pose.data());
    ADD_FAILURE() << "read a dropped frame";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("no longer kept"), std::string::npos) << e.what();
  }
  // Between frames, a read is the blend of the two.
  std::vector<float> a(pose.size()), b(pose.size());
  stream.read_frame(ready - 3, a.data());
  stream.read_frame(ready - 2, b.data());
  stream.read_time((double(ready - 3) + 0.25) / 15, pose.data());
  for (size_t k = 0; k < pose.size(); ++k) EXPECT_NEAR(pose[k], 0.75f * a[k] + 0.25f * b[k], 1e-5f);
  // A finished stream holds its last frame to the end of the speech, and no further.
  stream.read_time(double(ready) / 15, pose.data());
  stream.read_frame(ready - 1, a.data());
  EXPECT_EQ(pose, a);
  EXPECT_THROW(stream.read_time(double(ready + 1) / 15, pose.data()), Error);
  EXPECT_THROW(stream.read_time(-1, pose.data()), Error);
  EXPECT_THROW(stream.read_time(NAN, pose.data()), Error);
}

TEST_F(Stream, ResetStartsTheNextLineAfresh) {
  GestureStream fresh(model_, options()), reused(model_, options());
  const std::vector<float> expected = stream_all(fresh, *speech_, 3200);
  const std::vector<float> half(speech_->samples.begin(), speech_->samples.begin() + speech_->size() / 2);
  reused.push(half.data(), int64_t(half.size()), kSpeechSampleRate, 1);
  reused.process();
  reused.reset();
  EXPECT_EQ(reused.frames_ready(), 0);
  EXPECT_EQ(stream_all(reused, *speech_, 3200), expected);
}

// Every bone pointing the same way, a pose no take has: a keyframe a dialogue system might ask for.
std::vector<float> raised_pose(int64_t pose_dim) {
  std::vector<float> pose;
  for (int64_t b = 0; b < pose_dim / 3; ++b) pose.insert(pose.end(), {0.0f, 0.8f, 0.6f});
  return pose;
}

TEST_F(Stream, KeyframesAreHitExactlyAndLedIntoAndOutOf) {
  GestureStream plain(model_, options(0.5)), pinned(model_, options(0.5));
  const int64_t d = pinned.pose_dim(), at = 40;
  const std::vector<float> without = stream_all(plain, *speech_, 320);
  // A pose the character takes elsewhere, as a gesture clip's frame would be.
  const std::vector<float> pose(without.begin() + 12 * d, without.begin() + 13 * d);
  // Inserted while the stream runs, once poses up to frame 20 are out.
  std::vector<float> with;
  for (int64_t i = 0; i < speech_->size(); i += 320) {
    pinned.push(speech_->samples.data() + i, std::min<int64_t>(320, speech_->size() - i), kSpeechSampleRate, 1);
    pinned.process();
    if (pinned.frames_ready() >= 20 && pinned.frames_ready() < 22) pinned.insert_keyframe(at, pose);
  }
  pinned.end_speech();
  pinned.process();
  with = read_all(pinned);
  ASSERT_EQ(with.size(), without.size());
  // The keyframe itself, exactly (to float rounding of the mean pose taken off and added back).
  for (int64_t k = 0; k < d; ++k) EXPECT_NEAR(with[size_t(at * d + k)], pose[size_t(k)], 1e-6) << "value " << k;
  // The radius around it moves towards the pose, and the frames before the stream reached it are untouched.
  const auto distance = [&](const std::vector<float>& m, int64_t f) {
    double sum = 0;
    for (int64_t k = 0; k < d; ++k) sum += std::pow(double(m[size_t(f * d + k)]) - pose[size_t(k)], 2);
    return std::sqrt(sum);
  };
  for (int64_t f = at - 2; f <= at + 2; ++f)
    if (f != at) EXPECT_LT(distance(with, f), distance(without, f)) << "frame " << f;
  for (int64_t f = 0; f < 20; ++f)
    for (int64_t k = 0; k < d; ++k) ASSERT_EQ(with[size_t(f * d + k)], without[size_t(f * d + k)]) << "frame " << f;
  // No jump into or out of it: every step near the keyframe within the
  // roughest step of the stream without it.
  const std::vector<double> steps = frame_step_degrees(with.data(), int64_t(with.size()) / d, d);
  const std::vector<double> plain_steps = frame_step_degrees(without.data(), int64_t(without.size()) / d, d);
  const double roughest = *std::max_element(plain_steps.begin(), plain_steps.end());
  for (int64_t f = at - 8; f < at + 8; ++f) EXPECT_LT(steps[size_t(f)], roughest) << "step " << f;
}

TEST_F(Stream, StartsFromTheCharactersPoseAndGoesOnFromItWithoutAJump) {
  GestureStream plain(model_, options(0.5));
  const std::vector<float> from_rest = stream_all(plain, *speech_, 320);
  const int64_t d = plain.pose_dim();
  // Four frames of a gesture well under way: what the character was doing when the line came.
  const std::vector<float> start(from_rest.begin() + 30 * d, from_rest.begin() + 34 * d);
  GestureStream started(model_, options(0.5));
  started.start_from(start);
  EXPECT_EQ(started.frames_ready(), 4);
  const std::vector<float> motion = stream_all(started, *speech_, 320);
  ASSERT_EQ(motion.size(), from_rest.size());
  for (size_t k = 0; k < start.size(); ++k) ASSERT_NEAR(motion[k], start[k], 1e-6) << "value " << k;
  const auto distance = [&](const std::vector<float>& m, int64_t f) {
    double sum = 0;
    for (int64_t k = 0; k < d; ++k) sum += std::pow(double(m[size_t(f * d + k)]) - start[size_t(3 * d + k)], 2);
    return std::sqrt(sum);
  };
  // It goes on from the start poses (a stream from rest is far from them there), with no jump out of them.
  for (int64_t f = 4; f < 8; ++f) EXPECT_LT(distance(motion, f), distance(from_rest, f)) << "frame " << f;
  const std::vector<double> steps = frame_step_degrees(motion.data(), int64_t(motion.size()) / d, d);
  const std::vector<double> plain_steps = frame_step_degrees(from_rest.data(), int64_t(from_rest.size()) / d, d);
  EXPECT_LT(steps[3], *std::max_element(plain_steps.begin(), plain_steps.end()));
  std::printf("step out of the start poses %.1f deg; the stream from rest: p50 %.1f, max %.1f deg\n", steps[3],
              percentile(plain_steps, 50), *std::max_element(plain_steps.begin(), plain_steps.end()));
  // Once frames are computed the start is fixed; reset() goes back to the rest pose, and one pose is enough.
  try {
    started.start_from(start);
    ADD_FAILURE() << "start poses taken after the stream's frames";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("reset()"), std::string::npos) << e.what();
  }
  started.reset();
  EXPECT_EQ(started.frames_ready(), 0);
  EXPECT_EQ(stream_all(started, *speech_, 320), from_rest);
  started.reset();
  started.start_from(std::vector<float>(start.begin(), start.begin() + d));
  EXPECT_EQ(started.frames_ready(), 1);
}

TEST_F(Stream, RefusesStartPosesOfTheWrongSizeOrValue) {
  GestureStream stream(model_, options());
  const int64_t d = stream.pose_dim();
  const std::vector<float> pose = raised_pose(d);
  std::vector<float> nan_pose = pose;
  nan_pose[4] = std::nanf("");
  std::vector<float> five;
  for (int i = 0; i < 5; ++i) five.insert(five.end(), pose.begin(), pose.end());
  for (const std::vector<float>& bad : {std::vector<float>{}, std::vector<float>(pose.begin(), pose.end() - 1), five,
                                        nan_pose}) {
    try {
      stream.start_from(bad);
      ADD_FAILURE() << bad.size() << " floats taken as start poses";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    }
  }
  EXPECT_EQ(stream.frames_ready(), 0);
  stream.start_from(pose);
  EXPECT_EQ(stream.frames_ready(), 1);
}

TEST_F(Stream, ReportsTheStrokesOfItsMotionAndTheSpeechOnsetsItHeardAsItGoes) {
  GestureStream stream(model_, options());
  std::vector<int64_t> strokes;
  std::vector<double> onsets;
  const auto take_events = [&] {
    while (const auto event = stream.poll_event()) {
      EXPECT_LT(event->frame, stream.frames_ready());  // reported once its frames are out
      if (event->kind == StreamEvent::Kind::kStroke) {
        EXPECT_DOUBLE_EQ(event->seconds, double(event->frame) / 15);
        strokes.push_back(event->frame);
      } else {
        EXPECT_EQ(event->frame, int64_t(std::floor(event->seconds * 15 + 1e-9)));
        onsets.push_back(event->seconds);
      }
    }
  };
  for (int64_t at = 0; at < speech_->size(); at += 640) {
    stream.push(speech_->samples.data() + at, std::min<int64_t>(640, speech_->size() - at), kSpeechSampleRate, 1);
    stream.process();
    take_events();
  }
  stream.end_speech();
  stream.process();
  take_events();
  // The same beats the BC metric finds in the whole streamed motion.
  const std::vector<float> motion = read_all(stream);
  const int64_t frames = int64_t(motion.size()) / stream.pose_dim();
  const MotionBeats beats =
      motion_beats(SkeletonKind::kTedExpressive, motion.data(), frames, official_bc_normalization(SkeletonKind::kTedExpressive));
  EXPECT_EQ(strokes, beats.frames);
  EXPECT_GT(strokes.size(), 3u);
  // Onsets in order, each heard once, most where the whole speech has one
  // too (a hop normalises the onset strength over the speech it heard).
  ASSERT_GT(onsets.size(), 3u);
  EXPECT_TRUE(std::is_sorted(onsets.begin(), onsets.end()));
  EXPECT_EQ(std::adjacent_find(onsets.begin(), onsets.end()), onsets.end());
  const std::vector<double> whole = audio::onset_times(speech_->samples.data(), speech_->size(),
                                                       audio::librosa_onset_settings(audio::kBeatConsistencyLibrosa));
  int64_t matched = 0;
  for (const double t : onsets)
    matched += std::any_of(whole.begin(), whole.end(), [&](double w) { return std::abs(w - t) < 0.07; });
  std::printf("%zu speech onsets streamed, %lld of them within 70 ms of one of the whole speech's %zu\n", onsets.size(),
              static_cast<long long>(matched), whole.size());
  EXPECT_GE(2 * matched, int64_t(onsets.size()));
  stream.reset();
  EXPECT_FALSE(stream.poll_event());
}

TEST_F(Stream, RefusesKeyframesInFramesAlreadyGivenOut) {
  GestureStream stream(model_, options());
  stream.push(speech_->samples.data(), 2 * kSpeechSampleRate, kSpeechSampleRate, 1);
  const int64_t ready = stream.process();
  ASSERT_GT(ready, 10);
  const std::vector<float> pose = raised_pose(stream.pose_dim());
  try {
    stream.insert_keyframe(ready - 1, pose);
    ADD_FAILURE() << "a keyframe in the past was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes go at frame " + std::to_string(ready) + " or later"), std::string::npos)
        << e.what();
  }
  std::vector<float> bad = pose;
  bad[4] = NAN;
  EXPECT_THROW(stream.insert_keyframe(ready + 5, bad), Error);
  EXPECT_THROW(stream.insert_keyframe(ready + 5, std::vector<float>(5, 1.0f)), Error);
  stream.insert_keyframe(ready, pose);  // the next frame out is still open
}

TEST_F(Stream, BadInputIsRefusedAndTheStreamGoesOn) {
  GestureStream stream(model_, options());
  std::vector<float> chunk(speech_->samples.begin(), speech_->samples.begin() + 4000);
  stream.push(chunk.data(), 2000, kSpeechSampleRate, 1);
  chunk[2100] = NAN;
  EXPECT_THROW(stream.push(chunk.data() + 2000, 2000, kSpeechSampleRate, 1), Error);
  EXPECT_THROW(stream.push(chunk.data(), 100, 48000, 1), Error);
  stream.push(chunk.data(), 0, kSpeechSampleRate, 1);
  stream.end_speech();
  EXPECT_THROW(stream.push(chunk.data(), 100, kSpeechSampleRate, 1), Error);
  stream.process();
  EXPECT_TRUE(stream.finished());
  EXPECT_EQ(stream.frames_ready(), frames_of(Waveform{std::vector<float>(2000)}));
}

TEST_F(Stream, ResetAndDestructionStopTheWorkersHopInFlight) {
  StreamOptions o = options();
  o.steps = 200;  // hops slow enough to be met in flight
  auto stream = std::make_unique<GestureStream>(model_, o);
  stream->start_worker();
  stream->push(speech_->samples.data(), speech_->size(), kSpeechSampleRate, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  stream->reset();  // the hop in flight belongs to the speech just cleared
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(stream->frames_ready(), 0) << "a hop of the cleared speech was emitted after the reset";
  stream->push(speech_->samples.data(), speech_->size(), kSpeechSampleRate, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  stream.reset();  // joins the worker: returns within one sampler step
}

TEST_F(Stream, RealLengthFramesHaveTheReferencesBonesAlongTheStreamsDirections) {
  GestureStream plain(model_, options()), small(model_, options()), whole(model_, options());
  small.set_reference(speaker());
  whole.set_reference(speaker());
  const std::vector<float> unit = stream_all(small, *speech_, 320);
  stream_all(whole, *speech_, speech_->size());
  const std::vector<float> real = read_all_real(small);
  ASSERT_EQ(real.size(), unit.size());
  EXPECT_EQ(real, read_all_real(whole)) << "the real-length frames depend on the chunks";
  EXPECT_EQ(stream_all(plain, *speech_, 320), unit) << "the reference changed the directions";

  // The same speech offline with the same reference and steps: its bone
  // lengths and its agreement with its own directions.
  GenerationOptions offline_options;
  offline_options.sampler = SamplerKind::kDdim;
  offline_options.steps = small.plan().generation.steps;
  offline_options.threads = 1;
  offline_options.reference_frame = speaker().bone_vectors;
  const GenerationResult offline = generate(*model_, *speech_, offline_options);
  const double bound = std::log(model_->manifest().srd_max_bone_length_ratio);
  ASSERT_GT(bound, 0) << "the shipped pack bounds its bone lengths";
  const std::vector<double> streamed_ratios = log_length_ratios(real, speaker().bone_vectors);
  const std::vector<double> offline_ratios = log_length_ratios(offline.real->dirs, speaker().bone_vectors);
  const std::vector<double> streamed_angles = bone_angles(real, unit);
  const std::vector<double> offline_angles = bone_angles(offline.real->dirs, offline.unit.dirs);
  std::printf("bone length / reference: streamed median %.3f, worst %.3f; offline median %.3f, worst %.3f "
              "(bound %.2f); real against unit directions: streamed p50 %.1f p95 %.1f deg, offline p50 %.1f p95 %.1f\n",
              std::exp(percentile(streamed_ratios, 50)), std::exp(largest_magnitude(streamed_ratios)),
              std::exp(percentile(offline_ratios, 50)), std::exp(largest_magnitude(offline_ratios)),
              std::exp(bound), percentile(streamed_angles, 50), percentile(streamed_angles, 95),
              percentile(offline_angles, 50), percentile(offline_angles, 95));
  EXPECT_LE(largest_magnitude(streamed_ratios), bound + 1e-5);
  // The speaker decoder's lengths as offline (the shipped one makes bones shorter than the reference's).
  EXPECT_NEAR(percentile(streamed_ratios, 50), percentile(offline_ratios, 50), std::log(1.05));
  // The speaker decoder's directions follow the stream's as closely as offline ones follow the take's.
  EXPECT_LT(percentile(streamed_angles, 50), percentile(offline_angles, 50) + 3);
  EXPECT_LT(percentile(streamed_angles, 95), percentile(offline_angles, 95) + 5);
  // No jump where hops meet: within the 99th-percentile step of the real-length take offline.
  const int64_t d = small.pose_dim(), frames = int64_t(real.size()) / d;
  const std::vector<double> real_steps = frame_step_degrees(real.data(), frames, d);
  const std::vector<double> offline_steps = frame_step_degrees(offline.real->dirs.data(), offline.real->frames, d);
  double join_max = 0;
  for (int64_t f = small.plan().hop_frames; f < frames; f += small.plan().hop_frames)
    join_max = std::max(join_max, real_steps[size_t(f - 1)]);
  std::printf("real-length joins max %.1f deg, offline real-length p99 %.1f deg\n", join_max,
              percentile(offline_steps, 99));
  EXPECT_LE(join_max, percentile(offline_steps, 99));
}

TEST_F(Stream, RealLengthGoesOutOfStartPosesAndThroughKeyframesAsOfflineTakesDo) {
  GestureStream plain(model_, options(0.5)), keyed(model_, options(0.5)), referenced_first(model_, options(0.5));
  const int64_t d = plain.pose_dim(), at = 40;
  const std::vector<float> unit = stream_all(plain, *speech_, 320);
  // Poses the character takes elsewhere: the start of a gesture under way, and a keyframe.
  const std::vector<float> start(unit.begin() + 30 * d, unit.begin() + 34 * d);
  const std::vector<float> pose(unit.begin() + 12 * d, unit.begin() + 13 * d);
  keyed.start_from(start);
  keyed.set_reference(speaker());  // start poses may come first
  EXPECT_EQ(read_all_real(keyed).size(), start.size()) << "the start poses have their real-length frames at once";
  keyed.insert_keyframe(at, pose);
  referenced_first.set_reference(speaker());
  referenced_first.start_from(start);
  referenced_first.insert_keyframe(at, pose);
  stream_all(keyed, *speech_, 320);
  stream_all(referenced_first, *speech_, 320);
  const std::vector<float> real = read_all_real(keyed);
  EXPECT_EQ(real, read_all_real(referenced_first)) << "the order of start_from and set_reference matters";
  // The same offline: a take seeded with the start poses, pinned to the
  // pose, with the reference. Out of the start and around the keyframe the
  // real-length motion moves about as abruptly as the take's does anywhere
  // (a quarter more at most: a stream's hops of 4 steps join frames guessed
  // with less speech than the take hears).
  GenerationOptions offline_options;
  offline_options.sampler = SamplerKind::kDdim;
  offline_options.steps = keyed.plan().generation.steps;
  offline_options.threads = 1;
  offline_options.seed_poses = start;
  offline_options.pins = {KeyframePin{at, pose}};
  offline_options.reference_frame = speaker().bone_vectors;
  const GenerationResult offline = generate(*model_, *speech_, offline_options);
  const std::vector<double> offline_steps = frame_step_degrees(offline.real->dirs.data(), offline.real->frames, d);
  const double offline_roughest = *std::max_element(offline_steps.begin(), offline_steps.end());
  const std::vector<double> steps = frame_step_degrees(real.data(), int64_t(real.size()) / d, d);
  const double out_of_start = *std::max_element(steps.begin(), steps.begin() + 8);
  const double around_keyframe = *std::max_element(steps.begin() + at - 8, steps.begin() + at + 8);
  std::printf("real-length steps: out of the start poses up to %.1f deg, around the keyframe up to %.1f deg; "
              "offline p50 %.1f, max %.1f deg (around its pin %.1f)\n",
              out_of_start, around_keyframe, percentile(offline_steps, 50), offline_roughest,
              *std::max_element(offline_steps.begin() + at - 8, offline_steps.begin() + at + 8));
  EXPECT_LE(out_of_start, 1.25 * offline_roughest);
  EXPECT_LE(around_keyframe, 1.25 * offline_roughest);
  EXPECT_LE(largest_magnitude(log_length_ratios(real, speaker().bone_vectors)),
            std::log(model_->manifest().srd_max_bone_length_ratio) + 1e-5);
}

TEST_F(Stream, RealLengthReadsNeedAReferenceAndFollowTheDirectionReadsRules) {
  StreamOptions o = options();
  o.history_seconds = 3;
  GestureStream stream(model_, o);
  speak_all(stream);
  std::vector<float> pose(size_t(stream.pose_dim())), a(pose.size()), b(pose.size());
  const auto expect_refused = [&](const std::function<void()>& call, ErrorCode code, const std::string& says) {
    try {
      call();
      ADD_FAILURE() << "not refused: " << says;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  EXPECT_FALSE(stream.has_reference());
  expect_refused([&] { stream.read_frame_real(stream.frames_ready() - 1, pose.data()); }, ErrorCode::kInvalidArgument,
                 "no reference set");
  expect_refused([&] { stream.set_reference(speaker()); }, ErrorCode::kInvalidArgument, "reset() first");
  stream.reset();
  stream.set_reference(speaker());
  speak_all(stream);
  const int64_t ready = stream.frames_ready();
  expect_refused([&] { stream.read_frame_real(ready, pose.data()); }, ErrorCode::kNotReady,
                 "frame " + std::to_string(ready) + " is not ready yet");
  expect_refused([&] { stream.read_frame_real(0, pose.data()); }, ErrorCode::kInvalidArgument, "no longer kept");
  expect_refused([&] { stream.read_time_real(NAN, pose.data()); }, ErrorCode::kInvalidArgument, "not a time");
  stream.read_frame_real(ready - 3, a.data());
  stream.read_frame_real(ready - 2, b.data());
  stream.read_time_real((double(ready - 3) + 0.25) / 15, pose.data());
  for (size_t k = 0; k < pose.size(); ++k) EXPECT_NEAR(pose[k], 0.75f * a[k] + 0.25f * b[k], 1e-6f);
  stream.read_time_real(double(ready) / 15, pose.data());  // a finished stream holds its last frame
  stream.read_frame_real(ready - 1, a.data());
  EXPECT_EQ(pose, a);
  // reset() keeps the reference; removing it stops real-length output.
  stream.reset();
  EXPECT_TRUE(stream.has_reference());
  stream.clear_reference();
  stream.push(speech_->samples.data(), kSpeechSampleRate, kSpeechSampleRate, 1);
  stream.process();
  expect_refused([&] { stream.read_frame_real(0, pose.data()); }, ErrorCode::kInvalidArgument, "no reference set");
}

TEST_F(Stream, AReferenceNeedsTheSpeakerDecoderAndAUsableSpeakerOfTheSkeleton) {
  auto pack = model::load_model_pack(C2G2_DEFAULT_MODEL_DIR);
  pack->srd = nullptr;
  pack->manifest.has_srd = false;
  GestureStream without_decoder(std::make_shared<const GestureModel>(pack), options());
  try {
    without_decoder.set_reference(speaker());
    ADD_FAILURE() << "a reference taken without a speaker decoder";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
    EXPECT_NE(std::string(e.what()).find("has no speaker-related decoder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(without_decoder.has_reference());
  GestureStream stream(model_, options());
  SpeakerProfile nan_bone = speaker(), short_frame = speaker(), other_skeleton = speaker();
  nan_bone.bone_vectors[7] = NAN;
  short_frame.bone_vectors.pop_back();
  other_skeleton.skeleton = SkeletonKind::kTedGesture;
  for (const SpeakerProfile& bad : {nan_bone, short_frame, other_skeleton})
    EXPECT_THROW(stream.set_reference(bad), Error) << bad.bone_vectors.size();
  EXPECT_FALSE(stream.has_reference());
}

}  // namespace
}  // namespace c2g2
