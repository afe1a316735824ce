// The latent diffusion stage's training clips: the frozen VQ-VAE's latents are
// computed once per run, equal what the VQ-VAE gives, and travel with batches.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "model/model_pack.h"
#include "test_paths.h"
#include "tiny_training.h"
#include "training/stage_factory.h"
#include "training/training_clips.h"

namespace c2g2 {
namespace {

TEST(TrainingLatents, LdmEncodesEachClipOnceWithTheFrozenVqVae) {
  const std::string root = test::temp_dir("training_latents");
  const std::string data = test::make_tiny_dataset(root + "/data", 24, 4);
  const auto path = [&](const std::string& name) { return root + "/" + name; };
  test::train_tiny(TrainingStage::kVqVae, data, test::write_tiny_recipe(path("cache_vq.json"), "vqvae", 2),
                   path("cache_vq"));
  const auto pack = model::load_model_pack(path("cache_vq"));
  const TrainingRecipe recipe = read_training_recipe(test::write_tiny_recipe(path("cache_ldm.json"), "ldm", 2));
  const auto stage = make_ldm_trainer(recipe, *pack, TrainingPlacement{});
  const TrainingClips clips = load_training_clips(data, read_clip_dataset_index(data), "train", true);
  const TrainingClips prepared = stage->prepare_clips(clips);
  ASSERT_TRUE(prepared.latent.defined() && prepared.seed_latent.defined());
  EXPECT_EQ(prepared.latent.size(0), clips.size());

  torch::NoGradGuard no_grad;
  pack->vqvae->eval();
  const TrainingClips rows = prepared.select(torch::tensor({5, 0, 17}, torch::kInt64));
  EXPECT_TRUE(torch::allclose(rows.latent, pack->vqvae->encode(rows.dir_vec), 1e-5, 1e-5));
  torch::Tensor seed_poses = torch::zeros_like(rows.dir_vec);
  const int64_t seed_frames = pack->dims.seed_frames;
  seed_poses.slice(1, 0, seed_frames).copy_(rows.dir_vec.slice(1, 0, seed_frames));
  EXPECT_TRUE(torch::allclose(rows.seed_latent, pack->vqvae->encode_seed(seed_poses), 1e-5, 1e-5));
  EXPECT_FALSE(torch::allclose(rows.seed_latent, rows.latent, 1e-3, 1e-3));
  EXPECT_THROW(stage->batch_loss(clips.slice(0, 4), BatchShard{}), Error);  // unprepared clips are refused
}

}  // namespace
}  // namespace c2g2
