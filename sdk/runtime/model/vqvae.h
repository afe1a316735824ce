// Stage 1: the temporal-aware VQ-VAE (the code's VQModel) and the parts the
// speaker-related decoder (CondVQModel) shares with it. Everything works on
// B × T × C tensors (time-major, channels last).
#pragma once

#include <torch/torch.h>

#include "model/layers.h"
#include "model/model_dims.h"
#include "model/quantizer.h"

namespace c2g2::model {

// LN/Linear residual levels rising 1×, 2×, 4× the base width, then LN,
// Linear down to the latent width and a depth-4 transformer.
struct VqEncoderImpl : torch::nn::Module {
  explicit VqEncoderImpl(const ModelDims& dims);
  torch::Tensor forward(const torch::Tensor& x);
  // The same pass, also returning the tensors before and after the
  // transformer (for diagnostics and conformance checks).
  torch::Tensor forward_until_transformer(const torch::Tensor& x, torch::Tensor* after_conv_in = nullptr);

  torch::nn::Linear conv_in{nullptr}, conv_out{nullptr};
  torch::nn::ModuleList down;
  UnusedMid mid{nullptr};
  torch::nn::LayerNorm norm_out{nullptr};
  TransformerEncoder out_transencoder{nullptr};
};
TORCH_MODULE(VqEncoder);

// Transformer first, then Linear up to 3× the base width and residual levels
// executed 2 → 1 → 0. With `condition_dim` > 0 the input is the latent
// concatenated with a per-clip condition (the SRD's speaker code).
struct VqDecoderImpl : torch::nn::Module {
  VqDecoderImpl(const ModelDims& dims, int64_t condition_dim = 0);
  torch::Tensor forward(const torch::Tensor& z) { return decode_transformed(out_transencoder(z)); }
  // Everything after the transformer: conv_in, the levels, norm_out, conv_out.
  torch::Tensor decode_transformed(const torch::Tensor& h);

  torch::nn::Linear conv_in{nullptr}, conv_out{nullptr};
  torch::nn::ModuleList up;
  UnusedMid mid{nullptr};
  torch::nn::LayerNorm norm_out{nullptr};
  TransformerEncoder out_transencoder{nullptr};
};
TORCH_MODULE(VqDecoder);

// The official PatchGAN discriminator. Its generator term is multiplied by
// zero in the official loss, so it never influences training or sampling; it
// exists so that official checkpoints load without leftovers.
struct PatchDiscriminatorImpl : torch::nn::Module {
  explicit PatchDiscriminatorImpl(int64_t pose_dim);
  torch::nn::Sequential main{nullptr};
};
TORCH_MODULE(PatchDiscriminator);

struct VqLossImpl : torch::nn::Module {
  explicit VqLossImpl(int64_t pose_dim);
  PatchDiscriminator discriminator{nullptr};
};
TORCH_MODULE(VqLoss);

// A kernel-1 Conv1d over time stored as the official d×d×1 weight, applied per
// frame as the Linear it is.
struct FrameConvImpl : torch::nn::Module {
  explicit FrameConvImpl(int64_t channels);
  torch::Tensor forward(const torch::Tensor& x);
  torch::Tensor weight, bias;
};
TORCH_MODULE(FrameConv);

struct VqVaeLoss {
  torch::Tensor total, reconstruction, commitment;
  torch::Tensor decoded;  // the reconstruction itself, B × 34 × D
};

struct VqVaeImpl : torch::nn::Module {
  explicit VqVaeImpl(const ModelDims& dims);

  // Continuous latent the diffusion model works in: quant_conv(E(x)).
  torch::Tensor encode(const torch::Tensor& x);
  // E(x) alone, the seed-pose conditioning of the diffusion model.
  torch::Tensor encode_seed(const torch::Tensor& x) { return encoder(x); }
  // encode_seed of a `frames`-long clip made of the B × k × D seed poses
  // followed by zeros (the mean pose).
  torch::Tensor encode_seed_frames(const torch::Tensor& seed_poses, int64_t frames) {
    torch::Tensor clip = torch::zeros({seed_poses.size(0), frames, seed_poses.size(2)}, seed_poses.options());
    clip.slice(1, 0, seed_poses.size(1)).copy_(seed_poses);
    return encode_seed(clip);
  }
  QuantizeResult quantize_latent(const torch::Tensor& latent, NoiseSource* noise = nullptr) {
    return quantize(latent, noise);
  }
  torch::Tensor decode(const torch::Tensor& quantized) { return decoder(post_quant_conv(quantized)); }
  torch::Tensor decode_codes(const torch::Tensor& code_idx) { return decode(quantize->dequantize(code_idx)); }
  // The official objective: mean |x − x̂| + 1.0 · commitment (the GAN term is 0).
  VqVaeLoss loss(const torch::Tensor& x, NoiseSource* noise = nullptr);

  ModelDims dims;
  VqEncoder encoder{nullptr};
  VqDecoder decoder{nullptr};
  VqLoss loss_module{nullptr};
  Quantizer quantize{nullptr};
  FrameConv quant_conv{nullptr}, post_quant_conv{nullptr};
};
TORCH_MODULE(VqVae);

}  // namespace c2g2::model
