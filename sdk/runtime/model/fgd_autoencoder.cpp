#include "model/fgd_autoencoder.h"

#include "core/error.h"

namespace c2g2::model {
namespace {

namespace nn = torch::nn;

// Conv1d (k3 s1, or k4 s2 when downsampling) → BN → LeakyReLU(0.2).
struct ConvNormReluImpl : nn::Module {
  ConvNormReluImpl(int64_t in, int64_t out, bool downsample) {
    conv = register_module("conv", nn::Conv1d(nn::Conv1dOptions(in, out, downsample ? 4 : 3).stride(downsample ? 2 : 1)));
    norm = register_module("norm", nn::BatchNorm1d(out));
  }
  torch::Tensor forward(const torch::Tensor& x) { return torch::leaky_relu(norm(conv(x)), 0.2); }
  nn::Conv1d conv{nullptr};
  nn::BatchNorm1d norm{nullptr};
};
TORCH_MODULE(ConvNormRelu);

// Frames left after the encoder's convolutions: −2, −2, (·−4)/2+1, −2.
int64_t conv_frames(int64_t frames) { return (frames - 4 - 4) / 2 + 1 - 2; }

}  // namespace

FgdEncoderImpl::FgdEncoderImpl(int64_t pose_dim, int64_t frames, int64_t feature_dim) {
  const int64_t length = conv_frames(frames);
  if (length < 1) fail(ErrorCode::kInvalidArgument, "FGD network: clips of " + std::to_string(frames) + " frames are too short");
  net = register_module("net", nn::Sequential(ConvNormRelu(pose_dim, 32, false), ConvNormRelu(32, 64, false),
                                              ConvNormRelu(64, 64, true), nn::Conv1d(nn::Conv1dOptions(64, 32, 3))));
  // The official "LeakyReLU(True)" has slope 1: an identity, kept out here.
  out_net = register_module("out_net", nn::Sequential(nn::Linear(32 * length, 256), nn::BatchNorm1d(256),
                                                      nn::Linear(256, 128), nn::BatchNorm1d(128),
                                                      nn::Linear(128, feature_dim)));
}

torch::Tensor FgdEncoderImpl::forward(const torch::Tensor& poses) {
  torch::Tensor h = net->forward(poses.transpose(1, 2));
  return out_net->forward(h.flatten(1));
}

FgdDecoderImpl::FgdDecoderImpl(int64_t pose_dim, int64_t frames_, int64_t feature_dim) : frames(frames_) {
  pre_net = register_module("pre_net", nn::Sequential(nn::Linear(feature_dim, 256), nn::BatchNorm1d(256),
                                                      nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)),
                                                      nn::Linear(256, 64 * frames)));
  net = register_module(
      "net", nn::Sequential(nn::Conv1d(nn::Conv1dOptions(64, 64, 3).padding(1)), nn::BatchNorm1d(64),
                            nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)),
                            nn::Conv1d(nn::Conv1dOptions(64, pose_dim, 3).padding(1))));
}

torch::Tensor FgdDecoderImpl::forward(const torch::Tensor& feature) {
  torch::Tensor h = pre_net->forward(feature).view({feature.size(0), 64, frames});
  return net->forward(h).transpose(1, 2);
}

FgdAutoencoderImpl::FgdAutoencoderImpl(int64_t pose_dim_, int64_t frames_, int64_t feature_dim_)
    : pose_dim(pose_dim_), frames(frames_), feature_dim(feature_dim_) {
  encoder = register_module("encoder", FgdEncoder(pose_dim, frames, feature_dim));
  decoder = register_module("decoder", FgdDecoder(pose_dim, frames, feature_dim));
}

}  // namespace c2g2::model
