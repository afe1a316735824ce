// Stage 3: the speaker-related decoder (SRD, the code's CondVQModel). A copy of
// the VQ-VAE whose decoder also takes a 64-d speaker code computed from one
// real-length reference frame, and outputs real-length direction vectors.
#pragma once

#include <torch/torch.h>

#include "model/vqvae.h"

namespace c2g2::model {

// ConditionalDecoder: reference frame → emb → linear_cond.{0,1} → speaker
// code, repeated over the frames and concatenated after the latent channels.
struct SpeakerDecoderImpl : VqDecoderImpl {
  explicit SpeakerDecoderImpl(const ModelDims& dims);
  torch::Tensor speaker_code(const torch::Tensor& reference_frame);  // B×D → B×64
  torch::Tensor forward(const torch::Tensor& z, const torch::Tensor& reference_frame);
  // The transformer's output for the concatenated input (diagnostics).
  torch::Tensor condition_and_transform(const torch::Tensor& z, const torch::Tensor& reference_frame);

  ResnetBlock emb{nullptr};
  torch::nn::ModuleList linear_cond;
};
TORCH_MODULE(SpeakerDecoder);

struct SpeakerVqVaeImpl : torch::nn::Module {
  explicit SpeakerVqVaeImpl(const ModelDims& dims);

  torch::Tensor encode(const torch::Tensor& x) { return quant_conv(encoder(x)); }
  QuantizeResult quantize_latent(const torch::Tensor& latent, NoiseSource* noise = nullptr) {
    return quantize(latent, noise);
  }
  // Real-length bone vectors from (straight-through) quantised latents.
  torch::Tensor decode(const torch::Tensor& quantized, const torch::Tensor& reference_frame) {
    return decoder(post_quant_conv(quantized), reference_frame);
  }
  torch::Tensor decode_codes(const torch::Tensor& code_idx, const torch::Tensor& reference_frame) {
    return decode(quantize->dequantize(code_idx), reference_frame);
  }
  // Official fine-tune objective: mean |s − SRD(z_q, s_0)| + commitment, for
  // `latent` = encode(x) of the clips (the encoder is frozen, so training
  // encodes every clip once). latent_noise > 0 (ours, a training
  // augmentation): Gaussian noise of that many standard deviations of the
  // batch's latents is added before quantisation, so the decoder also learns
  // from the neighbouring codes a diffusion sample lands on (torch's global
  // generator draws it).
  VqVaeLoss loss(const torch::Tensor& latent, const torch::Tensor& real, const torch::Tensor& reference_frame,
                 NoiseSource* noise = nullptr, double latent_noise = 0.0);

  ModelDims dims;
  VqEncoder encoder{nullptr};
  SpeakerDecoder decoder{nullptr};
  VqLoss loss_module{nullptr};
  Quantizer quantize{nullptr};
  FrameConv quant_conv{nullptr}, post_quant_conv{nullptr};
};
TORCH_MODULE(SpeakerVqVae);

}  // namespace c2g2::model
