// The VQ-VAE, the speaker-related decoder and the quantiser's training update
// against tensors recorded from the official implementation.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "golden_tensors.h"
#include "model/speaker_decoder.h"
#include "model/vqvae.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using model::ModelDims;
using test::all_close;
using test::equal_ints;
using test::golden;
using test::scalar_rel_close;

// The golden VQ-VAE file omits the never-executed mid blocks and discriminator.
const std::vector<std::string> kUnexecuted = {"encoder.mid.", "decoder.mid.", "loss.discriminator."};

model::VqVae load_vqvae(const SafetensorsFile& file) {
  model::VqVae vq(ModelDims::ted_expressive());
  model::StateDictLoader loader(file);
  loader.load(*vq, "model.", kUnexecuted);
  vq->eval();
  return vq;
}

TEST(VqVaeConformance, ForwardMatchesOfficialTensors) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/vqvae.safetensors");
  model::VqVae vq = load_vqvae(file);
  const torch::Tensor x = golden(file, "input.x");

  torch::Tensor conv_in;
  torch::Tensor before_transformer = vq->encoder->forward_until_transformer(x, &conv_in);
  EXPECT_TRUE(all_close(conv_in, golden(file, "output.enc_conv_in"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(before_transformer, golden(file, "output.enc_conv_out"), 1e-5, 1e-5));
  torch::Tensor enc = vq->encoder(x);
  EXPECT_TRUE(all_close(enc, golden(file, "output.enc"), 1e-5, 1e-5));
  torch::Tensor latent = vq->encode(x);
  EXPECT_TRUE(all_close(latent, golden(file, "output.latent"), 1e-5, 1e-5));

  model::QuantizeResult q = vq->quantize_latent(latent);
  EXPECT_TRUE(equal_ints(q.code_idx, golden(file, "output.code_idx")));
  EXPECT_TRUE(all_close(q.quantized, golden(file, "output.quant"), 1e-5, 1e-5));
  EXPECT_TRUE(scalar_rel_close(q.commit_loss, golden(file, "output.commit_loss"), 1e-5));
  EXPECT_TRUE(scalar_rel_close(q.perplexity, golden(file, "output.perplexity"), 1e-6));

  torch::Tensor post = vq->post_quant_conv(q.quantized);
  EXPECT_TRUE(all_close(post, golden(file, "output.post_quant"), 1e-5, 1e-5));
  torch::Tensor dec_tr = vq->decoder->out_transencoder(post);
  EXPECT_TRUE(all_close(dec_tr, golden(file, "output.dec_transformer_out"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(vq->decoder->conv_in(dec_tr), golden(file, "output.dec_conv_in"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(vq->decode(q.quantized), golden(file, "output.recon"), 1e-5, 1e-5));
  // The official decode_code is broken; row lookup + decode is the intended path.
  EXPECT_TRUE(all_close(vq->decode_codes(golden(file, "output.code_idx")), golden(file, "output.recon"), 1e-5, 1e-5));
}

TEST(VqVaeConformance, TrainingLossMatchesOfficialObjective) {
  C2G2_GOLDEN_OR_SKIP(dir);
  const auto file = SafetensorsFile::open(dir + "/vqvae.safetensors");
  model::VqVae vq = load_vqvae(file);
  vq->train();
  vq->quantize->adopt_codebook();  // the golden run had the quantiser initialised
  // The EMA update after the loss tiles the 68 rows with jitter; it does not
  // influence this step's loss.
  model::SeededNoise jitter(1);
  model::VqVaeLoss loss = vq->loss(golden(file, "input.x"), &jitter);
  EXPECT_TRUE(scalar_rel_close(loss.total, golden(file, "output.train_loss"), 1e-6));
  EXPECT_TRUE(scalar_rel_close(loss.reconstruction, golden(file, "output.train_rec_loss"), 1e-6));
  EXPECT_TRUE(scalar_rel_close(loss.commitment, golden(file, "output.train_commit_loss"), 1e-6));
  loss.total.backward();  // gradients reach the encoder through the straight-through path
  EXPECT_GT(vq->encoder->conv_in->weight.grad().abs().sum().item<double>(), 0.0);
  EXPECT_FALSE(vq->quantize->codebook.requires_grad());
}

TEST(SpeakerDecoderConformance, DecodesGivenCodesWithReferenceFrame) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto srd_file = SafetensorsFile::open(dir + "/srd.safetensors");
  model::SpeakerVqVae srd(ModelDims::ted_expressive());
  model::StateDictLoader loader(srd_file);
  loader.load(*srd->decoder, "model.decoder.", {"mid."});
  loader.load(*srd->post_quant_conv, "model.post_quant_conv.");
  loader.load(*srd->quantize, "model.quantize.");
  loader.expect_all_used_under("model.");
  srd->eval();

  const torch::Tensor codes = golden(srd_file, "input.code_idx");
  const torch::Tensor cond = golden(srd_file, "input.cond");
  torch::Tensor quant = srd->quantize->dequantize(codes);
  EXPECT_TRUE(all_close(quant, golden(srd_file, "output.quant"), 0, 0));
  torch::Tensor post = srd->post_quant_conv(quant);
  EXPECT_TRUE(all_close(post, golden(srd_file, "output.post_quant"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(srd->decoder->speaker_code(cond), golden(srd_file, "output.cond_emb"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(srd->decoder->condition_and_transform(post, cond), golden(srd_file, "output.transformer_out"),
                        1e-5, 1e-5));
  EXPECT_TRUE(all_close(srd->decode_codes(codes, cond), golden(srd_file, "output.srd_out"), 1e-5, 1e-5));
}

TEST(SpeakerDecoderConformance, RealLengthPathFromLatents) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto srd_file = SafetensorsFile::open(dir + "/srd.safetensors");
  const auto vq_file = SafetensorsFile::open(dir + "/vqvae.safetensors");
  model::SpeakerVqVae srd(ModelDims::ted_expressive());
  model::StateDictLoader srd_loader(srd_file);
  srd_loader.load(*srd, "model.", {"encoder.", "quant_conv.", "decoder.mid.", "loss.discriminator."});
  // The fine-tune copies the encoder and quant_conv from the VQ-VAE.
  model::StateDictLoader vq_loader(vq_file);
  vq_loader.load(*srd->encoder, "model.encoder.", {"mid."});
  vq_loader.load(*srd->quant_conv, "model.quant_conv.");
  srd->eval();

  torch::Tensor latent = srd->encode(golden(srd_file, "input.x"));
  EXPECT_TRUE(all_close(latent, golden(srd_file, "output.latent"), 1e-5, 1e-5));
  model::QuantizeResult q = srd->quantize_latent(latent);
  EXPECT_TRUE(equal_ints(q.code_idx, golden(srd_file, "output.code_idx_from_latent")));
  EXPECT_TRUE(all_close(q.quantized, golden(srd_file, "output.quant_from_latent"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(srd->decode(q.quantized, golden(srd_file, "input.cond")),
                        golden(srd_file, "output.srd_out_from_latent"), 1e-5, 1e-5));
}

TEST(QuantizerConformance, TrainingModeInitialisationEmaAndReset) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/quantizer_ema.safetensors");
  model::Quantizer q(1024, 128);
  q->train();

  // Step 1: 1088 rows ≥ 1024 codes, so initialisation takes the first rows and
  // draws nothing (no noise source given: a draw would throw).
  model::QuantizeResult r1 = q(golden(file, "input.x1"));
  EXPECT_TRUE(equal_ints(r1.code_idx.reshape({-1}), golden(file, "step1.code_idx")));
  EXPECT_TRUE(scalar_rel_close(r1.commit_loss, golden(file, "step1.commit_loss"), 1e-6));
  EXPECT_TRUE(scalar_rel_close(r1.perplexity, golden(file, "step1.perplexity"), 1e-6));
  EXPECT_TRUE(all_close(q->codebook, golden(file, "step1.codebook"), 1e-6, 1e-6));
  EXPECT_TRUE(all_close(q->code_sum(), golden(file, "step1.code_sum"), 1e-6, 1e-6));
  // Bit-exact counts: codes chosen once must land exactly on the 1.0 threshold.
  EXPECT_TRUE(all_close(q->code_count(), golden(file, "step1.code_count"), 0, 0));

  // Step 2: 68 rows are tiled with the recorded jitter; 953 codes are reset.
  model::RecordedNoise noise({golden(file, "noise.step2_update_tile")});
  model::QuantizeResult r2 = q(golden(file, "input.x2"), &noise);
  EXPECT_EQ(noise.used(), 1u);
  EXPECT_TRUE(equal_ints(r2.code_idx.reshape({-1}), golden(file, "step2.code_idx")));
  EXPECT_TRUE(all_close(r2.quantized, golden(file, "step2.x_d"), 1e-6, 1e-6));
  EXPECT_TRUE(scalar_rel_close(r2.commit_loss, golden(file, "step2.commit_loss"), 1e-6));
  EXPECT_TRUE(scalar_rel_close(r2.perplexity, golden(file, "step2.perplexity"), 1e-6));
  EXPECT_TRUE(all_close(q->codebook, golden(file, "step2.codebook"), 1e-6, 1e-6));
  EXPECT_TRUE(all_close(q->code_sum(), golden(file, "step2.code_sum"), 1e-6, 1e-6));
  EXPECT_TRUE(all_close(q->code_count(), golden(file, "step2.code_count"), 0, 0));
  const int64_t kept = (q->code_count() >= 1.0).sum().item<int64_t>();
  EXPECT_EQ(kept, 71);
}

}  // namespace
}  // namespace c2g2
