// The clip dataset files: writer → reader round trip, the index against its
// schema, and damaged datasets that the reader must refuse.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <functional>
#include <limits>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "dataset/clip_dataset_writer.h"
#include "io/atomic_file.h"
#include "io/safetensors.h"
#include "motion/dir_vec.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const SkeletonSpec& expressive() { return skeleton_spec(SkeletonKind::kTedExpressive); }

SampledClip clip_with(int seed) {
  SampledClip c;
  c.start_frame = seed * 10;
  c.real.resize(34 * 126);
  for (size_t i = 0; i < c.real.size(); ++i) c.real[i] = 0.01f * float((i * 7 + size_t(seed) * 13) % 41) - 0.2f;
  c.audio.resize(36267);
  for (size_t i = 0; i < c.audio.size(); ++i) c.audio[i] = float((i + size_t(seed)) % 200) / 200.0f - 0.5f;
  return c;
}

// Five clips, two per shard: train (2) | val (2) | train (1).
std::string write_small(const std::string& tag) {
  const std::string dir = test::temp_dir(tag) + "/ds";
  ClipDatasetWriter w(dir, SkeletonKind::kTedExpressive, MeanDirVecSource::kOfficial, expressive().mean_dir_vec, 2);
  const int64_t anna = w.speaker_id("anna"), ben = w.speaker_id("ben");
  EXPECT_EQ(w.speaker_id("anna"), anna);
  const int64_t take_a = w.source_id("a.c2m"), take_b = w.source_id("b.c2m");
  w.add("train", clip_with(0), anna, take_a);
  w.add("train", clip_with(1), anna, take_a);
  w.add("val", clip_with(2), ben, take_b);
  w.add("train", clip_with(3), ben, take_b);
  w.add("val", clip_with(4), ben, take_b);
  w.finish({{"note", "test"}});
  return dir;
}

json index_doc(const std::string& dir) { return json::parse(read_file(dir + "/dataset.json", 1 << 20)); }

TEST(DatasetFiles, RoundTrip) {
  const std::string dir = write_small("round_trip");
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  EXPECT_EQ(index.clip_count(), 5);
  EXPECT_EQ(index.speakers, std::vector<std::string>({"anna", "ben"}));
  EXPECT_EQ(index.sources, std::vector<std::string>({"a.c2m", "b.c2m"}));
  ASSERT_EQ(index.shards.size(), 3u);
  EXPECT_EQ(index.shards[0].file, "clips-00000.safetensors");
  EXPECT_EQ(index.shards[0].split, "train");
  EXPECT_EQ(index.shards[1].split, "val");
  EXPECT_EQ(index.shards[2].split, "train");
  EXPECT_EQ(index.shards[2].clips, 1);
  EXPECT_EQ(index.split_counts(), (std::map<std::string, int64_t>{{"train", 3}, {"val", 2}}));
  EXPECT_EQ(index.mean_dir_vec, expressive().mean_dir_vec);
  EXPECT_EQ(index.provenance["note"], "test");

  const ClipShard val = read_clip_shard(dir, index, 1);
  ASSERT_EQ(val.clips, 2);
  const SampledClip expected = clip_with(4);
  EXPECT_EQ(std::vector<float>(val.real.begin() + 34 * 126, val.real.end()), expected.real);
  EXPECT_EQ(std::vector<float>(val.audio.begin() + 36267, val.audio.end()), expected.audio);
  EXPECT_EQ(val.speaker, std::vector<int64_t>({1, 1}));
  EXPECT_EQ(val.source, std::vector<int64_t>({1, 1}));
  EXPECT_EQ(val.start_frame, std::vector<int64_t>({20, 40}));
  // dir_vec is the unit direction minus the mean.
  std::vector<float> unit = expected.real;
  normalise_bones(expressive(), unit.data(), 34);
  for (size_t i = 0; i < unit.size(); ++i)
    ASSERT_FLOAT_EQ(val.dir_vec[34 * 126 + i], unit[i] - expressive().mean_dir_vec[i % 126]) << i;
  EXPECT_NO_THROW(verify_clip_dataset(dir));
}

TEST(DatasetFiles, IndexMatchesSchema) {
  const std::string dir = write_small("schema");
  json doc = index_doc(dir);
  EXPECT_EQ(test::schema_errors("clip_dataset.schema.json", doc), std::vector<std::string>{})
      << test::joined(test::schema_errors("clip_dataset.schema.json", doc));
  json extra = doc;
  extra["extra"] = 1;
  EXPECT_FALSE(test::schema_errors("clip_dataset.schema.json", extra).empty());
  EXPECT_THROW(parse_clip_dataset_index(extra, "extra"), Error);
  json bad_file = doc;
  bad_file["shards"][0]["file"] = "../clips-00000.safetensors";
  EXPECT_FALSE(test::schema_errors("clip_dataset.schema.json", bad_file).empty());
  EXPECT_THROW(parse_clip_dataset_index(bad_file, "bad_file"), Error);
}

TEST(DatasetFiles, IndexInconsistenciesAreRejected) {
  const std::string dir = write_small("index");
  const json doc = index_doc(dir);
  const auto rejects = [&](const std::function<void(json&)>& edit, const std::string& what) {
    json d = doc;
    edit(d);
    try {
      parse_clip_dataset_index(d, "dataset.json");
      ADD_FAILURE() << what << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kParse) << what;
      EXPECT_NE(std::string(e.what()).find("dataset.json"), std::string::npos) << e.what();
    }
  };
  rejects([](json& d) { d["format"] = "c2g2-motion"; }, "format");
  rejects([](json& d) { d["version"] = 2; }, "version");
  rejects([](json& d) { d["clip_frames"] = 42; }, "clip_frames");
  rejects([](json& d) { d["audio_samples"] = 44800; }, "audio_samples");
  rejects([](json& d) { d["clip_count"] = 6; }, "clip_count");
  rejects([](json& d) { d["splits"]["val"] = 3; }, "split count");
  rejects([](json& d) { d["mean_dir_vec"]["values"].erase(0); }, "mean width");
  rejects([](json& d) { d["mean_dir_vec"]["source"] = "guessed"; }, "mean source");
  rejects([](json& d) { d["speakers"][1]["id"] = 5; }, "speaker id");
  rejects([](json& d) { d["shards"][1]["file"] = "clips-00000.safetensors"; }, "duplicate shard");
}

TEST(DatasetFiles, TruncatedShardIsRejected) {
  const std::string dir = write_small("truncated");
  const std::string path = dir + "/clips-00001.safetensors";
  fs::resize_file(path, fs::file_size(path) - 100);
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  EXPECT_NO_THROW(read_clip_shard(dir, index, 0));
  try {
    read_clip_shard(dir, index, 1);
    ADD_FAILURE() << "truncated shard accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("clips-00001.safetensors"), std::string::npos) << e.what();
  }
  EXPECT_THROW(verify_clip_dataset(dir), Error);
}

TEST(DatasetFiles, NonFiniteValueIsRejected) {
  const std::string dir = write_small("nan");
  const std::string path = dir + "/clips-00002.safetensors";
  SafetensorsFile file = SafetensorsFile::open(path);
  // dir_vec is written first, at the start of the data section.
  const size_t offset = size_t(file.at("audio").data - file.at("dir_vec").data);
  std::string bytes = read_file(path, 1 << 30);
  uint64_t header = 0;
  std::memcpy(&header, bytes.data(), 8);
  const size_t data_start = 8 + size_t(header);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bytes[data_start + offset + 4 * 10], &nan, 4);
  write_file_atomic(path, bytes);
  try {
    verify_clip_dataset(dir);
    ADD_FAILURE() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'audio' element 10 is not finite"), std::string::npos) << e.what();
  }
}

TEST(DatasetFiles, ShardDisagreeingWithTheIndexIsRejected) {
  const std::string dir = write_small("mismatch");
  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  const ClipShard good = read_clip_shard(dir, index, 0);
  const auto rewrite = [&](int64_t n, std::vector<int64_t> speaker, const std::string& split) {
    write_safetensors(dir + "/clips-00000.safetensors",
                      {{"dir_vec", DType::kF32, {n, 34, 126}, good.dir_vec.data()},
                       {"real", DType::kF32, {n, 34, 126}, good.real.data()},
                       {"audio", DType::kF32, {n, 36267}, good.audio.data()},
                       {"speaker", DType::kI64, {n}, speaker.data()},
                       {"source", DType::kI64, {n}, good.source.data()},
                       {"start_frame", DType::kI64, {n}, good.start_frame.data()}},
                      {{"format", kClipShardFormat}, {"split", split}});
  };
  rewrite(2, {0, 0}, "train");
  EXPECT_NO_THROW(read_clip_shard(dir, index, 0));
  rewrite(1, {0}, "train");  // the index says 2 clips
  EXPECT_THROW(read_clip_shard(dir, index, 0), Error);
  rewrite(2, {0, 7}, "train");  // no speaker 7
  EXPECT_THROW(read_clip_shard(dir, index, 0), Error);
  rewrite(2, {0, 0}, "val");  // listed as train
  EXPECT_THROW(read_clip_shard(dir, index, 0), Error);
}

TEST(DatasetFiles, WriterRefusesBadInput) {
  const std::string dir = write_small("refuse");
  EXPECT_THROW(ClipDatasetWriter(dir, SkeletonKind::kTedExpressive, MeanDirVecSource::kOfficial,
                                 expressive().mean_dir_vec),
               Error);  // not empty
  const std::string fresh = test::temp_dir("refuse_fresh") + "/ds";
  EXPECT_THROW(ClipDatasetWriter(fresh, SkeletonKind::kTedExpressive, MeanDirVecSource::kOfficial, {0.0f}), Error);
  ClipDatasetWriter w(fresh, SkeletonKind::kTedExpressive, MeanDirVecSource::kOfficial, expressive().mean_dir_vec);
  const int64_t s = w.speaker_id("anna"), src = w.source_id("a");
  EXPECT_THROW(w.add("Train!", clip_with(0), s, src), Error);
  EXPECT_THROW(w.add("train", clip_with(0), s + 1, src), Error);
  SampledClip short_audio = clip_with(0);
  short_audio.audio.resize(100);
  EXPECT_THROW(w.add("train", short_audio, s, src), Error);
  w.add("train", clip_with(0), s, src);
  const ClipDatasetIndex index = w.finish(json::object());
  EXPECT_EQ(index.clip_count(), 1);
  EXPECT_THROW(w.add("train", clip_with(0), s, src), Error);
  EXPECT_NO_THROW(verify_clip_dataset(fresh));
}

}  // namespace
}  // namespace c2g2
