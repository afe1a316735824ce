// build_synthetic_dataset on a small corpus: 2 speakers × 10 takes of two
// sentences each, a few seconds of synthesis per build.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <utility>
#include <vector>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "motion/skeleton.h"
#include "synthetic/synthetic_dataset.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

constexpr const char* kChildOut = "C2G2_SYNTH_DATASET_CHILD_OUT";
constexpr const char* kChildTakes = "C2G2_SYNTH_DATASET_CHILD_TAKES";

SyntheticDatasetOptions small_options() {
  SyntheticDatasetOptions o;
  o.corpus.seed = 5;
  o.corpus.speakers = 2;
  o.corpus.takes_per_speaker = 10;
  o.corpus.min_sentences = 2;
  o.corpus.max_sentences = 2;
  o.clips_per_shard = 64;
  return o;
}

std::vector<ClipShard> read_shards(const std::string& dir, const ClipDatasetIndex& index) {
  std::vector<ClipShard> shards;
  for (size_t i = 0; i < index.shards.size(); ++i) shards.push_back(read_clip_shard(dir, index, i));
  return shards;
}

TEST(SyntheticDataset, BuildsAVerifiedDatasetWithHeldOutTakesForEverySpeaker) {
  const std::string dir = test::temp_dir("synthetic_dataset") + "/ds";
  SyntheticDatasetOptions options = small_options();
  std::vector<std::pair<int64_t, int64_t>> progress;
  options.progress = [&](int64_t done, int64_t total) { progress.emplace_back(done, total); };
  const DatasetBuildReport report = build_synthetic_dataset(options, dir);

  ASSERT_EQ(progress.size(), 20u);
  for (size_t i = 0; i < progress.size(); ++i) EXPECT_EQ(progress[i], std::make_pair(int64_t(i + 1), int64_t(20)));
  ASSERT_NO_THROW(verify_clip_dataset(dir));
  EXPECT_FALSE(fs::exists(dir + "/.clips-partial"));
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  // The report is the index written (compared unordered: reading sorts provenance keys).
  EXPECT_EQ(nlohmann::json::parse(encode_clip_dataset_index(index).dump()),
            nlohmann::json::parse(encode_clip_dataset_index(report.index).dump()));

  std::vector<std::string> names;
  for (const SyntheticSpeaker& s : corpus_speakers(options.corpus)) names.push_back(s.name);
  EXPECT_EQ(index.speakers, names);
  const auto counts = index.split_counts();
  for (const char* split : {"train", "val", "test"}) EXPECT_GT(counts.count(split) ? counts.at(split) : 0, 0) << split;
  EXPECT_EQ(index.clip_count(), report.stats.kept);

  // Every take is a folder under takes/, its motion file a source, in corpus order.
  ASSERT_EQ(index.sources.size(), 20u);
  for (size_t t = 0; t < 20; ++t) {
    char name[64];
    std::snprintf(name, sizeof(name), "%s_take_%04zu", names[t / 10].c_str(), t % 10);
    const std::string folder = dir + "/takes/" + name;
    EXPECT_EQ(index.sources[t], folder + "/motion_real.json");
    for (const char* file : {"audio.wav", "motion_real.json", "motion_unit.json", "take.json"})
      EXPECT_TRUE(fs::is_regular_file(folder + "/" + file)) << folder << "/" << file;
  }

  // Clips sit in their take's default split, so each speaker has train, val
  // and test clips; the stored mean is that of the clips' unit vectors and is
  // what dir_vec has subtracted.
  const SkeletonSpec& spec = index.spec();
  const size_t bones = size_t(spec.dir_vec_width() / 3), frame_values = size_t(spec.dir_vec_width());
  std::vector<std::set<std::string>> speaker_splits(2);
  std::vector<double> sum(frame_values, 0.0);
  int64_t frames = 0;
  float worst_dir_vec = 0.0f;
  const std::vector<ClipShard> shards = read_shards(dir, index);
  for (size_t s = 0; s < shards.size(); ++s)
    for (int64_t c = 0; c < shards[s].clips; ++c) {
      EXPECT_EQ(index.shards[s].split, default_split(size_t(shards[s].source[size_t(c)])));
      speaker_splits[size_t(shards[s].speaker[size_t(c)])].insert(index.shards[s].split);
      for (int64_t f = 0; f < kWindowFrames; ++f, ++frames)
        for (size_t b = 0; b < bones; ++b) {
          const size_t at = (size_t(c * kWindowFrames + f)) * frame_values + b * 3;
          const float* v = shards[s].real.data() + at;
          const double norm = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
          for (size_t k = 0; k < 3; ++k) {
            const double unit = v[k] / norm;
            sum[b * 3 + k] += unit;
            worst_dir_vec = std::max(
                worst_dir_vec, std::fabs(float(unit) - index.mean_dir_vec[b * 3 + k] - shards[s].dir_vec[at + k]));
          }
        }
    }
  for (const auto& splits : speaker_splits) EXPECT_EQ(splits, (std::set<std::string>{"test", "train", "val"}));
  EXPECT_EQ(index.mean_source, MeanDirVecSource::kComputed);
  for (size_t i = 0; i < frame_values; ++i) EXPECT_NEAR(index.mean_dir_vec[i], sum[i] / double(frames), 1e-5) << i;
  EXPECT_LT(worst_dir_vec, 1e-5f);

  const nlohmann::ordered_json& corpus = index.provenance.at("synthetic_corpus");
  EXPECT_EQ(corpus.at("seed").get<uint64_t>(), 5u);
  EXPECT_EQ(corpus.at("speakers").get<int>(), 2);
  EXPECT_EQ(corpus.at("takes_per_speaker").get<int>(), 10);
  EXPECT_EQ(corpus.at("min_sentences").get<int>(), 2);
  EXPECT_EQ(corpus.at("max_sentences").get<int>(), 2);
  EXPECT_EQ(corpus.at("min_gap_s").get<double>(), options.corpus.min_gap_s);
  EXPECT_EQ(corpus.at("max_gap_s").get<double>(), options.corpus.max_gap_s);
  EXPECT_EQ(corpus.at("takes_dir").get<std::string>(), dir + "/takes");
  EXPECT_EQ(corpus.at("mean_dir_vec").get<std::string>(), "computed from these clips");
  EXPECT_EQ(index.provenance.at("sampling").at("kept").get<int64_t>(), index.clip_count());  // the builder's record
}

// espeak-ng output is reproducible from a fresh process (docs/synthetic_corpus.md),
// so the test builds in two children of this binary and compares: one with
// the takes inside the dataset, one with them elsewhere.
TEST(SyntheticDataset, SameSeedGivesIdenticalClipsAcrossProcesses) {
  if (const char* out = std::getenv(kChildOut)) {
    SyntheticDatasetOptions options = small_options();
    if (const char* takes = std::getenv(kChildTakes)) options.takes_dir = takes;
    build_synthetic_dataset(options, out);
    return;
  }
  const std::string root = test::temp_dir("synthetic_dataset_child");
  const std::string self = "/proc/" + std::to_string(::getpid()) + "/exe";
  const std::string filter = " --gtest_filter=SyntheticDataset.SameSeedGivesIdenticalClipsAcrossProcesses > /dev/null 2>&1";
  ASSERT_EQ(std::system((std::string(kChildOut) + "=" + root + "/a " + self + filter).c_str()), 0);
  ASSERT_EQ(std::system((std::string(kChildOut) + "=" + root + "/b " + kChildTakes + "=" + root + "/takes_b " + self +
                         filter).c_str()),
            0);
  EXPECT_FALSE(fs::exists(root + "/b/takes"));
  EXPECT_TRUE(fs::is_directory(root + "/takes_b"));

  const ClipDatasetIndex a = read_clip_dataset_index(root + "/a"), b = read_clip_dataset_index(root + "/b");
  EXPECT_EQ(a.mean_dir_vec, b.mean_dir_vec);
  EXPECT_EQ(a.split_counts(), b.split_counts());
  EXPECT_EQ(b.provenance.at("synthetic_corpus").at("takes_dir").get<std::string>(), root + "/takes_b");
  const std::vector<ClipShard> sa = read_shards(root + "/a", a), sb = read_shards(root + "/b", b);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t s = 0; s < sa.size(); ++s) {
    EXPECT_EQ(sa[s].real, sb[s].real) << "shard " << s;
    EXPECT_EQ(sa[s].dir_vec, sb[s].dir_vec) << "shard " << s;
    EXPECT_EQ(sa[s].audio, sb[s].audio) << "shard " << s;
    EXPECT_EQ(sa[s].start_frame, sb[s].start_frame) << "shard " << s;
  }
}

// A given mean (here the official constant, which differs from these clips'
// own) replaces the computed one: the index stores it, every clip has it
// subtracted, and the provenance says where it came from.
TEST(SyntheticDataset, SubtractsAGivenMeanPoseInsteadOfComputingOne) {
  const std::string dir = test::temp_dir("synthetic_dataset_given_mean") + "/ds";
  SyntheticDatasetOptions options = small_options();
  options.mean_dir_vec = skeleton_spec(SkeletonKind::kTedExpressive).mean_dir_vec;
  options.mean_dir_vec_from = "official constant";
  build_synthetic_dataset(options, dir);

  ASSERT_NO_THROW(verify_clip_dataset(dir));
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  EXPECT_EQ(index.mean_dir_vec, options.mean_dir_vec);
  EXPECT_EQ(index.provenance.at("synthetic_corpus").at("mean_dir_vec").get<std::string>(),
            "given, from official constant");
  const size_t frame_values = size_t(index.spec().dir_vec_width());
  std::vector<double> own_sum(frame_values, 0.0);
  float worst = 0.0f;
  for (const ClipShard& shard : read_shards(dir, index))
    for (size_t at = 0; at < shard.real.size(); at += 3) {
      const float* v = shard.real.data() + at;
      const double norm = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
      for (size_t k = 0; k < 3; ++k) {
        const float unit = float(v[k] / norm), mean = options.mean_dir_vec[(at + k) % frame_values];
        worst = std::max(worst, std::fabs(unit - mean - shard.dir_vec[at + k]));
        own_sum[(at + k) % frame_values] += unit;
      }
    }
  EXPECT_LT(worst, 1e-5f);
  // The clips' own mean is elsewhere, so a computed mean would have failed the check above.
  const double frames = double(index.clip_count() * kWindowFrames);
  double own_gap = 0.0;
  for (size_t i = 0; i < frame_values; ++i)
    own_gap = std::max(own_gap, std::fabs(own_sum[i] / frames - options.mean_dir_vec[i]));
  EXPECT_GT(own_gap, 0.05);
}

TEST(SyntheticDataset, RefusesAUsedDirectoryAndBadOptionsBeforeGenerating) {
  const std::string dir = test::temp_dir("synthetic_dataset_used");
  fs::create_directories(dir + "/old");
  try {
    build_synthetic_dataset(small_options(), dir);
    FAIL() << "a non-empty dataset directory was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/takes"));

  SyntheticDatasetOptions bad = small_options();
  bad.corpus.speakers = 0;
  EXPECT_THROW(build_synthetic_dataset(bad, test::temp_dir("synthetic_dataset_bad") + "/ds"), Error);
  EXPECT_THROW(build_synthetic_dataset(small_options(), ""), Error);

  // A given mean that does not fit the skeleton is refused, naming where it came from.
  const std::vector<float> official = skeleton_spec(SkeletonKind::kTedExpressive).mean_dir_vec;
  std::vector<float> nan_mean = official;
  nan_mean[7] = std::nanf("");
  for (const std::vector<float>& mean : {std::vector<float>(official.begin(), official.end() - 3), nan_mean}) {
    SyntheticDatasetOptions given = small_options();
    given.mean_dir_vec = mean;
    given.mean_dir_vec_from = "pack/manifest.json";
    const std::string out = test::temp_dir("synthetic_dataset_bad_mean") + "/ds";
    try {
      build_synthetic_dataset(given, out);
      FAIL() << "a mean pose of " << mean.size() << " values was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
      EXPECT_NE(std::string(e.what()).find("pack/manifest.json: the mean pose"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out + "/takes"));
  }
}

}  // namespace
}  // namespace c2g2
