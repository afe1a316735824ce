// c2g2 eval on tiny trained models: the table's rows exist and behave as their
// definitions demand (ground truth against itself, a motionless baseline), the
// JSON carries the same numbers, the streamed rows score a live stream of
// each clip, and mismatched inputs are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "engine/gesture_engine.h"
#include "evaluation/model_evaluation.h"
#include "evaluation/streamed_clips.h"
#include "metrics/beat_consistency.h"
#include "schema_validation.h"
#include "test_paths.h"
#include "tiny_training.h"
#include "training/training_clips.h"

namespace c2g2 {
namespace {

class Evaluation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string root = test::temp_dir("evaluation");
    dir_ = new std::string(root);
    const std::string data = test::make_tiny_dataset(root + "/data", 24, 4, 12);
    test::train_tiny(TrainingStage::kVqVae, data, test::write_tiny_recipe(root + "/vq.json", "vqvae", 30), root + "/vq");
    test::train_tiny(TrainingStage::kLatentDiffusion, data, test::write_tiny_recipe(root + "/ldm.json", "ldm", 6),
                     root + "/ldm", root + "/vq");
    test::train_tiny(TrainingStage::kSpeakerDecoder, data, test::write_tiny_recipe(root + "/srd.json", "srd", 20),
                     root + "/srd", root + "/ldm");
    test::train_tiny(TrainingStage::kFgd, data, test::write_tiny_recipe(root + "/fgd.json", "fgd", 20), root + "/fgd");
    EvaluationOptions o = quick_options();
    int64_t last = 0;
    o.progress = [&last](int64_t done, int64_t total) {
      EXPECT_EQ(done, last + 1);
      EXPECT_EQ(total, 24);
      last = done;
    };
    report_ = new EvaluationReport(evaluate_model(root + "/srd", root + "/fgd", data, o));
    EXPECT_EQ(last, 24);
  }
  static void TearDownTestSuite() {
    delete report_;
    delete dir_;
  }
  // DDIM-3 on one thread: what every evaluation here samples with.
  static EvaluationOptions quick_options() {
    EvaluationOptions o;
    o.generation.sampler = SamplerKind::kDdim;
    o.generation.steps = 3;
    o.generation.threads = 1;
    o.diversity_batch = 4;
    return o;
  }
  static EvaluationReport* report_;
  static std::string* dir_;
};
EvaluationReport* Evaluation::report_ = nullptr;
std::string* Evaluation::dir_ = nullptr;

TEST_F(Evaluation, HasEveryConditionOfTheTable) {
  const auto& r = *report_;
  EXPECT_EQ(r.clips, 12);
  EXPECT_EQ(r.split, "test");
  EXPECT_EQ(r.sampler, "ddim-3");
  EXPECT_DOUBLE_EQ(r.guidance_scale, 1.15);  // the pack's, none was asked for
  ASSERT_EQ(r.mean.conditions.size(), 6u);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].seed, 10u);
  for (const char* name : {"ground truth", "vq-vae reconstruction", "model", "mean pose", "random real clip",
                           "model, shuffled audio"})
    EXPECT_NO_THROW(r.condition(name)) << name;
}

TEST_F(Evaluation, RowsBehaveAsTheirDefinitions) {
  const auto& gt = report_->condition("ground truth");
  EXPECT_NEAR(gt.fgd, 0.0, 1e-6) << "the ground truth against itself";
  EXPECT_GT(gt.diversity_paper, 0.0);
  const auto& mean = report_->condition("mean pose");
  EXPECT_GT(mean.fgd, 0.0);
  EXPECT_TRUE(std::isnan(mean.bc_per_frame)) << "a motionless clip has no motion beat";
  EXPECT_TRUE(std::isnan(mean.bc_per_frame_other_audio));
  EXPECT_EQ(mean.bc_scored_clips, 0);
  EXPECT_EQ(mean.motion_beats_per_clip, 0.0);
  EXPECT_NEAR(mean.diversity_official, 0.0, 1e-5);  // identical clips: identical features
  EXPECT_NEAR(mean.diversity_paper, 0.0, 1e-5);
  // Real clips of the same split share the ground truth's distribution.
  EXPECT_LT(report_->condition("random real clip").fgd, mean.fgd);
  for (const auto& c : report_->mean.conditions)
    if (c.name != "mean pose") {
      EXPECT_TRUE(std::isfinite(c.fgd)) << c.name;
      EXPECT_GE(c.fgd, -1e-9) << c.name;
      // Every scored clip has at least one motion beat.
      EXPECT_GE(c.motion_beats_per_clip * static_cast<double>(report_->clips), static_cast<double>(c.bc_scored_clips))
          << c.name;
    }
  EXPECT_GT(report_->condition("model").bc_scored_clips, 0) << "the invariant above is tested on no clip";
  EXPECT_GE(report_->mean.bone_length_error_mean, 0.0);
  EXPECT_GE(report_->mean.bone_length_error_max, report_->mean.bone_length_error_mean);
}

// The other-audio column scores clip i's motion against clip i + k's audio
// (cyclically) for one k; it is not the clip's own.
TEST_F(Evaluation, OtherAudioBcScoresEachClipAgainstAnotherClipsSpeech) {
  const std::string data = *dir_ + "/data";
  const ClipDatasetIndex index = read_clip_dataset_index(data);
  std::vector<float> unit, audio;  // the test clips in shard order, as eval reads them
  for (size_t s = 0; s < index.shards.size(); ++s)
    if (index.shards[s].split == "test") {
      const ClipShard shard = read_clip_shard(data, index, s);
      unit.insert(unit.end(), shard.dir_vec.begin(), shard.dir_vec.end());
      audio.insert(audio.end(), shard.audio.begin(), shard.audio.end());
    }
  const size_t width = index.mean_dir_vec.size();
  for (size_t v = 0; v < unit.size(); ++v) unit[v] += index.mean_dir_vec[v % width];
  const int64_t n = report_->clips;
  const int64_t frames = static_cast<int64_t>(unit.size() / width) / n;
  const int64_t samples = static_cast<int64_t>(audio.size()) / n;
  ASSERT_EQ(static_cast<size_t>(frames * n) * width, unit.size());
  auto bc_shifted = [&](int64_t k) {
    metrics::BeatConsistencyOptions o = metrics::official_bc_options(index.skeleton);
    o.normalization = metrics::BcNormalization::kPerFrame;
    metrics::BeatConsistency bc(o);
    for (int64_t i = 0; i < n; ++i)
      bc.add_sample(unit.data() + static_cast<size_t>(i * frames) * width, frames,
                    audio.data() + ((i + k) % n) * samples, samples);
    return bc.value();
  };
  const auto& gt = report_->condition("ground truth");
  EXPECT_DOUBLE_EQ(gt.bc_per_frame, bc_shifted(0));
  int matches = 0;
  for (int64_t k = 1; k < n; ++k) matches += bc_shifted(k) == gt.bc_per_frame_other_audio;
  EXPECT_GE(matches, 1) << "the ground truth against another clip's audio, shifted by one offset";
  EXPECT_NE(gt.bc_per_frame_other_audio, gt.bc_per_frame);
}

TEST_F(Evaluation, JsonAndTableCarryTheNumbers) {
  const auto j = evaluation_json(*report_);
  EXPECT_EQ(j["format"], "c2g2-evaluation");
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", nlohmann::json::parse(j.dump()))), "");
  ASSERT_EQ(j["conditions"].size(), 6u);
  EXPECT_EQ(j["conditions"][2]["name"], "model");
  EXPECT_DOUBLE_EQ(j["conditions"][2]["fgd"].get<double>(), report_->condition("model").fgd);
  EXPECT_TRUE(j["conditions"][3]["bc_per_frame"].is_null());
  EXPECT_DOUBLE_EQ(j["conditions"][0]["motion_beats_per_clip"].get<double>(),
                   report_->condition("ground truth").motion_beats_per_clip);
  EXPECT_DOUBLE_EQ(j["conditions"][0]["bc_per_frame_other_audio"].get<double>(),
                   report_->condition("ground truth").bc_per_frame_other_audio);
  EXPECT_TRUE(j["conditions"][3]["bc_per_frame_other_audio"].is_null());
  EXPECT_TRUE(j.contains("speaker_decoder_bone_length_error"));
  EXPECT_DOUBLE_EQ(j["guidance_scale"].get<double>(), 1.15);
  const std::string table = format_evaluation_table(*report_);
  EXPECT_NE(table.find("model, shuffled audio"), std::string::npos);
  EXPECT_NE(table.find("other audio"), std::string::npos);
  EXPECT_NE(table.find("bone lengths"), std::string::npos);
}

TEST_F(Evaluation, GuidanceZeroMakesTheModelIgnoreTheSpeech) {
  EvaluationOptions o = quick_options();
  o.generation.guidance_scale = 0.0;
  const std::string& d = *dir_;
  const EvaluationReport r = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  EXPECT_EQ(r.guidance_scale, 0.0);
  EXPECT_NE(format_evaluation_table(r).find("guidance 0.00"), std::string::npos) << format_evaluation_table(r);
  // Only the unconditional branch runs, so another clip's audio changes nothing.
  const auto& own = r.condition("model");
  const auto& other = r.condition("model, shuffled audio");
  EXPECT_EQ(own.fgd, other.fgd);
  EXPECT_EQ(own.motion_beats_per_clip, other.motion_beats_per_clip);
  // The shuffled row's other-audio score is its motion against the audio it
  // was given, so with the speech ignored it is the model row's.
  EXPECT_EQ(own.bc_per_frame_other_audio, other.bc_per_frame_other_audio);
  EXPECT_EQ(own.bc_per_frame, other.bc_per_frame);
  EXPECT_NE(own.fgd, report_->condition("model").fgd) << "the pack's own scale gives other motion";
  o.generation.guidance_scale = 101.0;
  EXPECT_THROW(evaluate_model(d + "/srd", d + "/fgd", d + "/data", o), Error);
}

TEST_F(Evaluation, StochasticDdimIsNamedInTheReport) {
  EvaluationOptions o = quick_options();
  o.generation.ddim_eta = 0.5;
  o.max_clips = 4;
  o.diversity_batch = 2;
  const std::string& d = *dir_;
  const EvaluationReport r = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  EXPECT_EQ(r.sampler, "ddim-3-eta0.5");
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", evaluation_json(r))), "");
  o.generation.ddim_eta = 1.5;
  EXPECT_THROW(evaluate_model(d + "/srd", d + "/fgd", d + "/data", o), Error);
}

TEST_F(Evaluation, SeveralSeedsReportEachRunAndTheirMean) {
  EvaluationOptions o = quick_options();
  o.max_clips = 4;
  o.diversity_batch = 2;
  const std::string& d = *dir_;
  auto at_seed = [&](uint64_t seed) {
    EvaluationOptions one = o;
    one.seed = seed;
    one.generation.seed = seed;
    return evaluate_model(d + "/srd", d + "/fgd", d + "/data", one);
  };
  const EvaluationReport first = at_seed(10), second = at_seed(11);
  o.seed_count = 2;
  int64_t last = 0;
  o.progress = [&last](int64_t done, int64_t total) {
    EXPECT_EQ(done, last + 1);
    EXPECT_EQ(total, 2 * 2 * 4);  // own and shuffled audio at each seed
    last = done;
  };
  const EvaluationReport r = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  EXPECT_EQ(last, 16);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].seed, 10u);
  EXPECT_EQ(r.runs[1].seed, 11u);
  // Each run is the one-seed evaluation at its seed; the top level is their mean.
  for (const char* name : {"model", "model, shuffled audio", "random real clip"}) {
    EXPECT_EQ(r.runs[0].condition(name).fgd, first.condition(name).fgd) << name;
    EXPECT_EQ(r.runs[1].condition(name).fgd, second.condition(name).fgd) << name;
    EXPECT_DOUBLE_EQ(r.condition(name).fgd, 0.5 * (first.condition(name).fgd + second.condition(name).fgd)) << name;
    EXPECT_DOUBLE_EQ(r.condition(name).diversity_paper,
                     0.5 * (first.condition(name).diversity_paper + second.condition(name).diversity_paper))
        << name;
    EXPECT_DOUBLE_EQ(r.condition(name).bc_per_frame_other_audio,
                     0.5 * (first.condition(name).bc_per_frame_other_audio +
                            second.condition(name).bc_per_frame_other_audio))
        << name;
  }
  EXPECT_NE(first.condition("model").fgd, second.condition("model").fgd) << "the seeds sample different motion";
  EXPECT_TRUE(std::isnan(r.condition("mean pose").bc_per_frame));
  EXPECT_DOUBLE_EQ(r.mean.bone_length_error_mean,
                   0.5 * (first.mean.bone_length_error_mean + second.mean.bone_length_error_mean));
  EXPECT_EQ(r.mean.bone_length_error_max,
            std::max(first.mean.bone_length_error_max, second.mean.bone_length_error_max));

  const auto j = evaluation_json(r);
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", nlohmann::json::parse(j.dump()))), "");
  EXPECT_EQ(j["seeds"].dump(), "[10,11]");
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["runs"][1]["conditions"][2]["fgd"].get<double>(), second.condition("model").fgd);
  EXPECT_DOUBLE_EQ(j["conditions"][2]["fgd"].get<double>(), r.condition("model").fgd);
  EXPECT_FALSE(evaluation_json(first).contains("runs")) << "a one-seed report keeps its old shape";
  const std::string table = format_evaluation_table(r);
  EXPECT_NE(table.find("mean of 2 runs, seeds 10 to 11"), std::string::npos) << table;
  EXPECT_NE(table.find("\n11 "), std::string::npos) << "a line per seed\n" << table;

  o.progress = nullptr;
  o.seed_count = 0;
  EXPECT_THROW(evaluate_model(d + "/srd", d + "/fgd", d + "/data", o), Error);
}

TEST_F(Evaluation, BoneLengthBoundCapsTheErrorAndReportsWhatItMoved) {
  const std::string& d = *dir_;
  // The same decoder (same seed and recipe) in a pack that bounds its bones.
  test::train_tiny(TrainingStage::kSpeakerDecoder, d + "/data",
                   test::write_tiny_recipe(d + "/srd_bounded.json", "srd", 20, R"(, "max_bone_length_ratio": 1.05)"),
                   d + "/srd_bounded", d + "/ldm");
  EvaluationOptions o = quick_options();
  o.max_clips = 4;
  o.diversity_batch = 2;
  o.seed_count = 2;
  const EvaluationReport plain = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  const EvaluationReport bounded = evaluate_model(d + "/srd_bounded", d + "/fgd", d + "/data", o);
  ASSERT_GT(plain.mean.bone_length_error_max, 0.05) << "the tiny decoder never leaves the bound: nothing is tested";
  EXPECT_EQ(plain.max_bone_length_ratio, 0.0);
  EXPECT_EQ(plain.mean.bone_lengths_bounded, 0.0);
  EXPECT_EQ(bounded.max_bone_length_ratio, 1.05);
  EXPECT_LE(bounded.mean.bone_length_error_max, 0.05 + 1e-5);
  EXPECT_LT(bounded.mean.bone_length_error_mean, plain.mean.bone_length_error_mean);
  EXPECT_GT(bounded.mean.bone_lengths_bounded, 0.0);
  EXPECT_LT(bounded.mean.bone_lengths_bounded, 1.0);
  EXPECT_DOUBLE_EQ(bounded.mean.bone_lengths_bounded,
                   0.5 * (bounded.runs[0].bone_lengths_bounded + bounded.runs[1].bone_lengths_bounded));
  EXPECT_EQ(bounded.condition("model").fgd, plain.condition("model").fgd) << "the bound touched the unit motion";

  const auto j = nlohmann::json::parse(evaluation_json(bounded).dump());
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", j)), "");
  EXPECT_EQ(j["max_bone_length_ratio"], 1.05);
  EXPECT_DOUBLE_EQ(j["runs"][1]["speaker_decoder_bone_length_error"]["bounded_fraction"].get<double>(),
                   bounded.runs[1].bone_lengths_bounded);
  const auto plain_json = evaluation_json(plain);
  EXPECT_FALSE(plain_json.contains("max_bone_length_ratio"));
  EXPECT_FALSE(plain_json["speaker_decoder_bone_length_error"].contains("bounded_fraction"));
  EXPECT_NE(format_evaluation_table(bounded).find("bounds them at x1.05"), std::string::npos)
      << format_evaluation_table(bounded);
}

TEST_F(Evaluation, StreamedRowsScoreTheStreamAtEachLookahead) {
  EvaluationOptions o = quick_options();
  o.max_clips = 4;
  o.diversity_batch = 2;
  const std::string& d = *dir_;
  const EvaluationReport plain = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  o.stream_lookaheads = {0.0, 0.5};
  o.stream_steps = 2;
  int64_t last = 0;
  o.progress = [&last](int64_t done, int64_t total) {
    EXPECT_EQ(done, last + 1);
    EXPECT_EQ(total, 4 * 4);  // own and shuffled audio, then a stream per look-ahead
    last = done;
  };
  const EvaluationReport r = evaluate_model(d + "/srd", d + "/fgd", d + "/data", o);
  EXPECT_EQ(last, 16);
  ASSERT_EQ(r.mean.conditions.size(), 8u);
  EXPECT_EQ(r.mean.conditions[6].name, "model, streamed, look-ahead 0 s");
  EXPECT_EQ(r.mean.conditions[7].name, "model, streamed, look-ahead 0.5 s");
  ASSERT_EQ(r.streamed.size(), 2u);
  EXPECT_EQ(r.streamed[0].lookahead_seconds, 0.0);
  EXPECT_DOUBLE_EQ(r.streamed[0].latency_seconds, 2.0 / 15) << "without look-ahead a hop waits for its own frames";
  EXPECT_EQ(r.streamed[1].lookahead_seconds, 0.5);
  EXPECT_DOUBLE_EQ(r.streamed[1].latency_seconds, 0.5);
  EXPECT_EQ(r.stream_sampler, "ddim-2");
  EXPECT_EQ(r.stream_hop_frames, 2);  // the stream's default
  const auto& model = r.condition("model");
  for (const auto& row : r.streamed) {
    const auto& s = r.condition(row.name);
    EXPECT_TRUE(std::isfinite(s.fgd)) << row.name;
    EXPECT_GE(s.fgd, -1e-9) << row.name;
    EXPECT_NE(s.fgd, model.fgd) << row.name << ": the stream samples other motion than the offline window";
    EXPECT_TRUE(std::isfinite(s.diversity_official) && std::isfinite(s.diversity_paper)) << row.name;
    EXPECT_GT(s.motion_beats_per_clip, 0.0) << row.name << ": the streamed clips move";
    EXPECT_GE(s.motion_beats_per_clip * static_cast<double>(r.clips), static_cast<double>(s.bc_scored_clips));
  }
  EXPECT_NE(r.condition(r.streamed[0].name).fgd, r.condition(r.streamed[1].name).fgd)
      << "the look-ahead changes what the stream samples";
  for (size_t c = 0; c < plain.mean.conditions.size(); ++c)
    EXPECT_EQ(r.mean.conditions[c].fgd, plain.mean.conditions[c].fgd) << "streamed rows change no other row";

  const auto j = nlohmann::json::parse(evaluation_json(r).dump());
  EXPECT_EQ(test::joined(test::schema_errors("evaluation.schema.json", j)), "");
  EXPECT_EQ(j["conditions"][7]["name"], "model, streamed, look-ahead 0.5 s");
  EXPECT_DOUBLE_EQ(j["conditions"][7]["fgd"].get<double>(), r.condition(r.streamed[1].name).fgd);
  EXPECT_EQ(j["streamed"]["sampler"], "ddim-2");
  EXPECT_DOUBLE_EQ(j["streamed"]["rows"][1]["latency_seconds"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["streamed"]["rows"][1]["fgd_over_model"].get<double>(),
                   r.condition(r.streamed[1].name).fgd / model.fgd);
  EXPECT_FALSE(evaluation_json(plain).contains("streamed")) << "a report without streams keeps its old shape";
  const std::string table = format_evaluation_table(r);
  EXPECT_NE(table.find("\nmodel, streamed, look-ahead 0.5 s "), std::string::npos) << table;
  EXPECT_NE(table.find("model, streamed, look-ahead 0 s (latency 0.133 s): FGD / model FGD "), std::string::npos)
      << table;
  EXPECT_NE(table.find("streamed: sampler ddim-2, hops of 2 frames, speech in 20 ms chunks"), std::string::npos)
      << table;
}

TEST_F(Evaluation, StreamedRowsRefuseBadStreamsBeforeSampling) {
  EvaluationOptions o = quick_options();
  o.max_clips = 4;
  o.progress = [](int64_t, int64_t) { ADD_FAILURE() << "sampled before the streams were checked"; };
  auto message = [&] {
    try {
      evaluate_model(*dir_ + "/srd", *dir_ + "/fgd", *dir_ + "/data", o);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  o.stream_lookaheads = {0.5, 2.5};
  EXPECT_EQ(message(), "eval: the stream at look-ahead 2.5 s: lookahead 2.5 s is outside 0 .. 2 s");
  o.stream_lookaheads = {-0.1};
  EXPECT_NE(message().find("lookahead -0.1 s is outside"), std::string::npos);
  o.stream_lookaheads = {0.5, 0.5};
  EXPECT_EQ(message(), "eval: stream look-ahead 0.5 s is given twice");
  o.stream_lookaheads = {0.5};
  o.stream_hop_frames = 31;
  EXPECT_NE(message().find("hop_frames 31 is outside 0 .. 30"), std::string::npos);
  o.stream_hop_frames = 0;
  o.stream_steps = 51;  // the tiny pack's schedule has 50
  EXPECT_NE(message().find("eval: the stream at look-ahead 0.5 s: "), std::string::npos);
}

// The streams start from the ground truth's first frames, as the model row's windows do.
TEST_F(Evaluation, StreamedClipsStartFromTheGroundTruth) {
  const std::string data = *dir_ + "/data";
  const ClipDatasetIndex index = read_clip_dataset_index(data);
  const TrainingClips clips = load_training_clips(data, index, "test", true).slice(0, 2);
  const auto model = GestureModel::load(*dir_ + "/srd");
  StreamOptions options;
  options.steps = 2;
  int64_t done = 0;
  auto stream = [&](uint64_t seed) {
    return stream_clips(model, clips.dir_vec, clips.audio, options, seed, 4, [&] { ++done; });
  };
  const torch::Tensor streamed = stream(10);
  EXPECT_EQ(done, 2);
  ASSERT_EQ(streamed.sizes(), clips.dir_vec.sizes());
  const torch::Tensor start_miss = (streamed.slice(1, 0, 4) - clips.dir_vec.slice(1, 0, 4)).abs().max();
  EXPECT_LT(start_miss.item<float>(), 1e-5) << "frames 0 .. 3 are the ground truth's";
  EXPECT_GT((streamed.slice(1, 4) - clips.dir_vec.slice(1, 4)).abs().max().item<float>(), 1e-3)
      << "the rest is sampled";
  EXPECT_TRUE(torch::equal(stream(10), streamed)) << "the same seed streams the same motion";
  EXPECT_FALSE(torch::equal(stream(11), streamed)) << "the seed reaches the streams";
}

TEST_F(Evaluation, RefusesMismatchedInputs) {
  EvaluationOptions o;
  o.generation.threads = 1;
  auto message = [&](const std::string& pack, const std::string& fgd, const std::string& data) {
    try {
      evaluate_model(pack, fgd, data, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string& d = *dir_;
  EXPECT_NE(message(d + "/vq", d + "/fgd", d + "/data").find("train ldm"), std::string::npos);
  EXPECT_NE(message(d + "/srd", d + "/vq", d + "/data").find("c2g2-fgd-network"), std::string::npos);
  o.split = "nosuchsplit";
  EXPECT_NE(message(d + "/srd", d + "/fgd", d + "/data").find("nosuchsplit"), std::string::npos);
}

}  // namespace
}  // namespace c2g2
