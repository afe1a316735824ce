// The FGD feature network (spec §9.2): the pose autoencoder of Yoon et al.
// (TED Gesture) / HA2G's motion autoencoder (TED Expressive). Its encoder —
// three Conv1d+BN+LeakyReLU(0.2) blocks, a Conv1d, then Linear+BN layers
// with identity activations — maps a 34-frame clip in model space to the
// feature whose statistics FGD compares. The decoder only exists to train
// the encoder (reconstruction); it is this SDK's own and never used for FGD.
#pragma once

#include <torch/torch.h>

namespace c2g2::model {

struct FgdEncoderImpl : torch::nn::Module {
  FgdEncoderImpl(int64_t pose_dim, int64_t frames, int64_t feature_dim);
  torch::Tensor forward(const torch::Tensor& poses);  // B×T×D → B×F

  torch::nn::Sequential net{nullptr}, out_net{nullptr};
};
TORCH_MODULE(FgdEncoder);

struct FgdDecoderImpl : torch::nn::Module {
  FgdDecoderImpl(int64_t pose_dim, int64_t frames, int64_t feature_dim);
  torch::Tensor forward(const torch::Tensor& feature);  // B×F → B×T×D

  int64_t frames;
  torch::nn::Sequential pre_net{nullptr}, net{nullptr};
};
TORCH_MODULE(FgdDecoder);

struct FgdAutoencoderImpl : torch::nn::Module {
  FgdAutoencoderImpl(int64_t pose_dim, int64_t frames, int64_t feature_dim);
  torch::Tensor reconstruct(const torch::Tensor& poses) { return decoder(encoder(poses)); }

  int64_t pose_dim, frames, feature_dim;
  FgdEncoder encoder{nullptr};
  FgdDecoder decoder{nullptr};
};
TORCH_MODULE(FgdAutoencoder);

}  // namespace c2g2::model
