// The speaker decoder's latent_noise augmentation: it moves the codes the
// decoder sees, and at 0 it draws nothing, so plain recipes train as before.
#include <gtest/gtest.h>

#include "model/speaker_decoder.h"

namespace c2g2 {
namespace {

TEST(SrdLatentNoise, JittersTheCodesOnlyWhenAsked) {
  torch::manual_seed(11);
  model::SpeakerVqVae srd(model::ModelDims::ted_gesture());
  srd->eval();  // nearest-code quantisation with the codebook as it is
  {
    torch::NoGradGuard no_grad;
    srd->quantize->codebook.normal_();
  }
  const torch::Tensor real = torch::randn({2, 34, 27});
  const torch::Tensor x = srd->encode(torch::randn({2, 34, 27})).detach();
  const torch::Tensor reference = real.select(1, 0);

  torch::manual_seed(3);
  const model::VqVaeLoss clean = srd->loss(x, real, reference, nullptr, 0.0);
  const torch::Tensor next_draw = torch::rand({4});
  torch::manual_seed(3);
  EXPECT_TRUE(torch::equal(next_draw, torch::rand({4}))) << "latent_noise 0 drew from the generator";
  EXPECT_TRUE(torch::equal(clean.decoded, srd->loss(x, real, reference, nullptr, 0.0).decoded));

  torch::manual_seed(3);
  const model::VqVaeLoss jittered = srd->loss(x, real, reference, nullptr, 1.0);
  EXPECT_FALSE(torch::equal(clean.decoded, jittered.decoded)) << "the jittered latents decode the same";
  EXPECT_NE(clean.reconstruction.item<double>(), jittered.reconstruction.item<double>());
}

}  // namespace
}  // namespace c2g2
