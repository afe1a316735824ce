// Building blocks shared by the VQ-VAE, the SRD and the noise predictor, named
// so that their parameters carry the official state-dict keys.
#pragma once

#include <torch/torch.h>

namespace c2g2::model {

// The code's "ResnetBlock": LN → Linear → LN → Linear plus a (projected)
// shortcut. It has no activation and no dropout: that is the official model.
struct ResnetBlockImpl : torch::nn::Module {
  ResnetBlockImpl(int64_t in_channels, int64_t out_channels);
  torch::Tensor forward(const torch::Tensor& x);

  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};
  torch::nn::Linear conv1{nullptr}, conv2{nullptr};
  torch::nn::Linear nin_shortcut{nullptr};  // only when the widths differ
};
TORCH_MODULE(ResnetBlock);

// A stack of ResnetBlocks registered as "block.<i>" (one VQ level).
struct ResnetLevelImpl : torch::nn::Module {
  ResnetLevelImpl(const std::vector<std::pair<int64_t, int64_t>>& widths);
  torch::Tensor forward(torch::Tensor x);

  torch::nn::ModuleList block;
};
TORCH_MODULE(ResnetLevel);

// The constructed-but-never-run "mid" blocks; kept so checkpoints load strictly.
struct UnusedMidImpl : torch::nn::Module {
  explicit UnusedMidImpl(int64_t channels);
  ResnetBlock block_1{nullptr}, block_2{nullptr};
};
TORCH_MODULE(UnusedMid);

// timm ViT attention: fused qkv, heads split contiguously, scale after q·kᵀ.
struct AttentionImpl : torch::nn::Module {
  AttentionImpl(int64_t dim, int64_t num_heads);
  torch::Tensor forward(const torch::Tensor& x);

  int64_t num_heads;
  double scale;
  torch::nn::Linear qkv{nullptr}, proj{nullptr};
};
TORCH_MODULE(Attention);

struct MlpImpl : torch::nn::Module {
  MlpImpl(int64_t dim, int64_t hidden);
  torch::Tensor forward(const torch::Tensor& x);

  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(Mlp);

// Pre-norm transformer block: x + attn(LN(x)), then + mlp(LN(x)).
struct TransformerBlockImpl : torch::nn::Module {
  TransformerBlockImpl(int64_t dim, int64_t num_heads, double mlp_ratio = 4.0);
  torch::Tensor forward(torch::Tensor x);

  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};
  Attention attn{nullptr};
  Mlp mlp{nullptr};
  // In training mode only: dropout on the attention and MLP outputs before
  // they join the residual stream. Not in the official model (0).
  double residual_dropout = 0.0;

 private:
  torch::Tensor dropped(const torch::Tensor& h) const;  // h, with residual_dropout in training
};
TORCH_MODULE(TransformerBlock);

// Linear(w, w) → Identity → Linear(w, w), registered as out.0 / out.2. The
// official head is built with LeakyReLU(True), i.e. slope 1.0: the identity.
struct LinearIdentityLinearImpl : torch::nn::Module {
  LinearIdentityLinearImpl(int64_t in, int64_t mid, int64_t out);
  torch::Tensor forward(const torch::Tensor& x);

  torch::nn::Linear first{nullptr}, second{nullptr};
};
TORCH_MODULE(LinearIdentityLinear);

// The code's "TransformerEncoder": Linear, learned 34-frame positional table,
// pre-norm blocks, LN, Linear-identity-Linear head.
struct TransformerEncoderImpl : torch::nn::Module {
  TransformerEncoderImpl(int64_t dim, int64_t depth, int64_t num_heads, int64_t num_frames = 34);
  torch::Tensor forward(torch::Tensor x);

  torch::Tensor pos_embedding;
  torch::nn::Linear linear{nullptr};
  torch::nn::ModuleList blocks;
  torch::nn::LayerNorm norm{nullptr};
  LinearIdentityLinear out{nullptr};
};
TORCH_MODULE(TransformerEncoder);

// Adds the learned positional table as the official code does: all 34 rows for
// a 34-frame input, otherwise the single row at index T′ to every frame (a quirk
// of the reference that matters only for short repaint ground truths).
torch::Tensor add_positional_table(const torch::Tensor& x, const torch::Tensor& table);

torch::nn::LayerNorm make_layer_norm(int64_t channels);

// The transformers' own initialisation: Xavier-uniform Linear weights, zero
// biases, LayerNorm (1, 0), for every submodule (callable from a constructor).
// Positional tables keep their N(0, 1) draw.
void init_transformer_weights(torch::nn::Module& module);

// While one lives on this thread, init_transformer_weights draws nothing: a
// model built to receive every weight from a file (model_pack.cpp) skips a
// random initialisation the file overwrites (a fifth of a warm load).
class WeightsFromFileScope {
 public:
  WeightsFromFileScope();
  ~WeightsFromFileScope();
  WeightsFromFileScope(const WeightsFromFileScope&) = delete;
  WeightsFromFileScope& operator=(const WeightsFromFileScope&) = delete;
};

}  // namespace c2g2::model
