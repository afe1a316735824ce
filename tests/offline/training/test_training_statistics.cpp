// With a parameter average swapped in, the latent diffusion stage recomputes
// its audio encoder's BatchNorm statistics as the mean over the training
// clips, for the weights now live.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dataset/clip_dataset.h"
#include "model/model_pack.h"
#include "test_paths.h"
#include "tiny_training.h"
#include "training/stage_factory.h"
#include "training/training_clips.h"

namespace c2g2 {
namespace {

TEST(TrainingStatistics, LdmRecomputesTheAudioEncoderBatchNormForTheLiveWeights) {
  const std::string root = test::temp_dir("training_statistics");
  const std::string data = test::make_tiny_dataset(root + "/data", 24, 4);
  test::train_tiny(TrainingStage::kVqVae, data, test::write_tiny_recipe(root + "/vq.json", "vqvae", 2), root + "/vq");
  const auto pack = model::load_model_pack(root + "/vq");
  const auto stage = make_ldm_trainer(read_training_recipe(test::write_tiny_recipe(root + "/ldm.json", "ldm", 2)), *pack,
                                      TrainingPlacement{});
  const TrainingClips clips = load_training_clips(data, read_clip_dataset_index(data), "train", true);
  ASSERT_LE(clips.size(), 64) << "one chunk, so the mean is that chunk's";

  torch::nn::Module& ldm = stage->checkpoint_module();
  auto parameters = ldm.named_parameters();
  auto buffers = ldm.named_buffers();
  const std::string first = "audio_encoder.feat_extractor.";
  {
    torch::NoGradGuard no_grad;
    parameters[first + "0.weight"].mul_(1.5);  // as if other weights were swapped in
    buffers[first + "1.running_mean"].fill_(7.0);
  }
  stage->recompute_statistics(clips);

  torch::NoGradGuard no_grad;
  const torch::Tensor h = torch::conv1d(clips.audio.unsqueeze(1), parameters[first + "0.weight"],
                                        parameters[first + "0.bias"], 5, 1600);
  EXPECT_TRUE(torch::allclose(buffers[first + "1.running_mean"], h.mean(std::vector<int64_t>{0, 2}), 1e-4, 1e-5));
  EXPECT_TRUE(torch::allclose(buffers[first + "1.running_var"], h.var(std::vector<int64_t>{0, 2}, /*unbiased=*/true), 1e-3, 1e-5));
  // Training goes on with the momentum the model was built with.
  const auto* bn = ldm.named_modules()[first + "1"]->as<torch::nn::BatchNorm1dImpl>();
  ASSERT_NE(bn, nullptr);
  EXPECT_TRUE(bn->options.momentum().has_value());
}

}  // namespace
}  // namespace c2g2
