#include "model/speaker_decoder.h"

namespace c2g2::model {

SpeakerDecoderImpl::SpeakerDecoderImpl(const ModelDims& dims) : VqDecoderImpl(dims, dims.speaker_dim) {
  emb = register_module("emb", ResnetBlock(dims.pose_dim, dims.speaker_hidden));
  linear_cond = register_module("linear_cond", torch::nn::ModuleList());
  linear_cond->push_back(ResnetBlock(dims.speaker_hidden, dims.speaker_dim));
  linear_cond->push_back(ResnetBlock(dims.speaker_dim, dims.speaker_dim));
}

torch::Tensor SpeakerDecoderImpl::speaker_code(const torch::Tensor& reference_frame) {
  torch::Tensor c = emb(reference_frame);
  for (const auto& block : *linear_cond) c = block->as<ResnetBlockImpl>()->forward(c);
  return c;
}

torch::Tensor SpeakerDecoderImpl::condition_and_transform(const torch::Tensor& z, const torch::Tensor& reference_frame) {
  torch::Tensor code = speaker_code(reference_frame).unsqueeze(1).expand({-1, z.size(1), -1});
  return out_transencoder(torch::cat({z, code}, -1));
}

torch::Tensor SpeakerDecoderImpl::forward(const torch::Tensor& z, const torch::Tensor& reference_frame) {
  return decode_transformed(condition_and_transform(z, reference_frame));
}

SpeakerVqVaeImpl::SpeakerVqVaeImpl(const ModelDims& d) : dims(d) {
  encoder = register_module("encoder", VqEncoder(d));
  decoder = register_module("decoder", SpeakerDecoder(d));
  loss_module = register_module("loss", VqLoss(d.pose_dim));
  quantize = register_module("quantize", Quantizer(d.codebook_size, d.latent_dim));
  quant_conv = register_module("quant_conv", FrameConv(d.latent_dim));
  post_quant_conv = register_module("post_quant_conv", FrameConv(d.latent_dim));
}

VqVaeLoss SpeakerVqVaeImpl::loss(const torch::Tensor& latent, const torch::Tensor& real,
                                 const torch::Tensor& reference_frame, NoiseSource* noise, double latent_noise) {
  torch::Tensor z = latent;
  if (latent_noise > 0.0) {
    torch::NoGradGuard no_grad;
    // Drawn on the CPU in float32 whatever z's placement (the same numbers).
    z = z + latent_noise * z.std() * torch::randn(z.sizes()).to(z.options());
  }
  QuantizeResult q = quantize(z, noise);
  VqVaeLoss l;
  l.decoded = decode(q.quantized, reference_frame);
  l.reconstruction = (real - l.decoded).abs().mean();
  l.commitment = q.commit_loss;
  l.total = l.reconstruction + 1.0 * l.commitment;
  return l;
}

}  // namespace c2g2::model
