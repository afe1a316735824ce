// A dataset built end to end from the real BEAT2 take in ../shared/assets
// (mocap/beat2_2_scott_0_1_1/SOURCE.md): SMPL-X import, sampling, files.
#include <gtest/gtest.h>

#include <cmath>

#include "dataset/dataset_builder.h"
#include "mocap/mocap_import.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

const char* kTake = "/mocap/beat2_2_scott_0_1_1/2_scott_0_1_1";

TEST(DatasetAssets, Beat2TakeBuildsADataset) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string map = test::schema_path("joint_maps/smplx.json");
  const DatasetTake take{assets + kTake + std::string(".npz"), map, assets + kTake + std::string(".wav"), "scott", ""};
  MocapImportOptions real;
  real.representation = DirRepresentation::kRealLength;
  const Motion motion = import_mocap(take.motion_path, read_joint_map(map), real);
  ASSERT_NEAR(double(motion.frames), 1906 / 2.0, 1.0);  // 63.5 s at 15 fps

  const std::string dir = test::temp_dir("beat2_dataset") + "/ds";
  DatasetBuildOptions options;
  options.clips_per_shard = 40;
  const DatasetBuildReport report = build_clip_dataset({take}, dir, options);
  EXPECT_EQ(report.stats.windows, (motion.frames - 42) / 10 + 1);
  EXPECT_EQ(report.stats.rejected_words, 0);  // no transcript given
  // A seated monologue with gestures: most windows pass the filters.
  EXPECT_GT(report.stats.kept, report.stats.windows / 2);
  EXPECT_EQ(report.stats.kept, report.index.clip_count());
  EXPECT_EQ(report.index.split_counts().at("train"), report.stats.kept);  // take 0 → train
  EXPECT_EQ(report.index.speakers, std::vector<std::string>({"scott"}));
  EXPECT_EQ(report.index.shards.size(), size_t((report.stats.kept + 39) / 40));

  const ClipDatasetIndex index = read_clip_dataset_index(dir);
  EXPECT_EQ(index.clip_count(), report.stats.kept);
  const nlohmann::json doc = nlohmann::json::parse(encode_clip_dataset_index(index).dump());
  EXPECT_TRUE(test::schema_errors("clip_dataset.schema.json", doc).empty())
      << test::joined(test::schema_errors("clip_dataset.schema.json", doc));
  verify_clip_dataset(dir);
  // The clips are the imported motion's frames, cut where they say.
  const ClipShard first = read_clip_shard(dir, index, 0);
  const size_t width = 126;
  for (int64_t c = 0; c < first.clips; ++c)
    for (size_t i = 0; i < 34 * width; i += 97)
      ASSERT_EQ(first.real[size_t(c) * 34 * width + i], motion.dirs[size_t(first.start_frame[size_t(c)]) * width + i]);
}

TEST(DatasetAssets, Beat2ComputedMeanIsCloseToUnitWhereBonesAreStiff) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string map = test::schema_path("joint_maps/smplx.json");
  const DatasetTake take{assets + kTake + std::string(".npz"), map, assets + kTake + std::string(".wav"), "scott",
                         "val"};
  DatasetBuildOptions options;
  options.mean_source = MeanDirVecSource::kComputed;
  const DatasetBuildReport report = build_clip_dataset({take}, test::temp_dir("beat2_mean") + "/ds", options);
  EXPECT_EQ(report.index.mean_source, MeanDirVecSource::kComputed);
  EXPECT_EQ(report.index.split_counts().at("val"), report.stats.kept);
  // Bone 0 (spine → neck) barely turns while speaking: its mean direction
  // keeps nearly unit length and points up (−y), like the official one.
  const std::vector<float>& m = report.index.mean_dir_vec;
  const double len = std::sqrt(double(m[0]) * m[0] + double(m[1]) * m[1] + double(m[2]) * m[2]);
  EXPECT_GT(len, 0.95);
  EXPECT_LT(m[1], -0.9f);
  for (float v : m) EXPECT_LE(std::fabs(v), 1.0f);
}

}  // namespace
}  // namespace c2g2
