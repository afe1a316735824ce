#include "model/vqvae.h"

namespace c2g2::model {

VqEncoderImpl::VqEncoderImpl(const ModelDims& dims) {
  const int64_t ch = dims.vq_hidden;
  conv_in = register_module("conv_in", torch::nn::Linear(dims.pose_dim, ch));
  down = register_module("down", torch::nn::ModuleList());
  const int64_t mult[] = {1, 2, 4};
  int64_t width = ch;
  for (int64_t m : mult) {
    down->push_back(ResnetLevel(std::vector<std::pair<int64_t, int64_t>>{{width, ch * m}, {ch * m, ch * m}}));
    width = ch * m;
  }
  mid = register_module("mid", UnusedMid(width));
  norm_out = register_module("norm_out", make_layer_norm(width));
  conv_out = register_module("conv_out", torch::nn::Linear(width, dims.latent_dim));
  out_transencoder = register_module("out_transencoder", TransformerEncoder(dims.latent_dim, 4, 4, dims.frames));
}

torch::Tensor VqEncoderImpl::forward_until_transformer(const torch::Tensor& x, torch::Tensor* after_conv_in) {
  torch::Tensor h = conv_in(x);
  if (after_conv_in) *after_conv_in = h;
  for (const auto& level : *down) h = level->as<ResnetLevelImpl>()->forward(h);
  return conv_out(norm_out(h));
}

torch::Tensor VqEncoderImpl::forward(const torch::Tensor& x) {
  return out_transencoder(forward_until_transformer(x));
}

VqDecoderImpl::VqDecoderImpl(const ModelDims& dims, int64_t condition_dim) {
  const int64_t ch = dims.vq_hidden;
  const int64_t in = dims.latent_dim + condition_dim;
  const int64_t mult[] = {1, 2, 3};
  int64_t width = ch * mult[2];
  out_transencoder = register_module("out_transencoder", TransformerEncoder(in, 2, 4, dims.frames));
  conv_in = register_module("conv_in", torch::nn::Linear(in, width));
  mid = register_module("mid", UnusedMid(width));
  // up[i] is level i; levels run from the widest (2) down to 0.
  std::vector<ResnetLevel> levels(3, nullptr);
  for (int i = 2; i >= 0; --i) {
    const int64_t out = ch * mult[i];
    levels[i] = ResnetLevel(std::vector<std::pair<int64_t, int64_t>>{{width, out}, {out, out}, {out, out}});
    width = out;
  }
  up = register_module("up", torch::nn::ModuleList());
  for (auto& level : levels) up->push_back(level);
  norm_out = register_module("norm_out", make_layer_norm(width));
  conv_out = register_module("conv_out", torch::nn::Linear(width, dims.pose_dim));
}

torch::Tensor VqDecoderImpl::decode_transformed(const torch::Tensor& transformed) {
  torch::Tensor h = conv_in(transformed);
  for (int i = static_cast<int>(up->size()) - 1; i >= 0; --i) h = up[i]->as<ResnetLevelImpl>()->forward(h);
  return conv_out(norm_out(h));
}

PatchDiscriminatorImpl::PatchDiscriminatorImpl(int64_t pose_dim) {
  using torch::nn::BatchNorm1d;
  using torch::nn::Conv1d;
  using torch::nn::Conv1dOptions;
  auto lrelu = [] { return torch::nn::LeakyReLU(torch::nn::LeakyReLUOptions().negative_slope(0.2)); };
  main = register_module(
      "main", torch::nn::Sequential(Conv1d(Conv1dOptions(pose_dim, 64, 4).stride(2).padding(1)), lrelu(),
                                    Conv1d(Conv1dOptions(64, 128, 4).stride(2).padding(1)), BatchNorm1d(128), lrelu(),
                                    Conv1d(Conv1dOptions(128, 256, 4).stride(2).padding(1)), BatchNorm1d(256), lrelu(),
                                    Conv1d(Conv1dOptions(256, 512, 4).stride(1).padding(1)), BatchNorm1d(512), lrelu(),
                                    Conv1d(Conv1dOptions(512, 1, 4).stride(1).padding(1))));
}

VqLossImpl::VqLossImpl(int64_t pose_dim) {
  discriminator = register_module("discriminator", PatchDiscriminator(pose_dim));
}

FrameConvImpl::FrameConvImpl(int64_t channels) {
  // PyTorch's Conv1d default init (kaiming-uniform a=√5 ⇒ U(±1/√fan_in)).
  const double bound = 1.0 / std::sqrt(static_cast<double>(channels));
  weight = register_parameter("weight", torch::empty({channels, channels, 1}).uniform_(-bound, bound));
  bias = register_parameter("bias", torch::empty({channels}).uniform_(-bound, bound));
}

torch::Tensor FrameConvImpl::forward(const torch::Tensor& x) {
  return torch::nn::functional::linear(x, weight.squeeze(-1), bias);
}

VqVaeImpl::VqVaeImpl(const ModelDims& d) : dims(d) {
  encoder = register_module("encoder", VqEncoder(d));
  decoder = register_module("decoder", VqDecoder(d));
  loss_module = register_module("loss", VqLoss(d.pose_dim));
  quantize = register_module("quantize", Quantizer(d.codebook_size, d.latent_dim));
  quant_conv = register_module("quant_conv", FrameConv(d.latent_dim));
  post_quant_conv = register_module("post_quant_conv", FrameConv(d.latent_dim));
}

torch::Tensor VqVaeImpl::encode(const torch::Tensor& x) { return quant_conv(encoder(x)); }

VqVaeLoss VqVaeImpl::loss(const torch::Tensor& x, NoiseSource* noise) {
  QuantizeResult q = quantize(encode(x), noise);
  torch::Tensor recon = decode(q.quantized);
  VqVaeLoss l;
  l.reconstruction = (x - recon).abs().mean();
  l.commitment = q.commit_loss;
  l.decoded = recon;
  l.total = l.reconstruction + 1.0 * l.commitment;
  return l;
}

}  // namespace c2g2::model
