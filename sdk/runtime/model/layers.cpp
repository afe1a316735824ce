#include "model/layers.h"

namespace c2g2::model {

torch::nn::LayerNorm make_layer_norm(int64_t channels) {
  return torch::nn::LayerNorm(torch::nn::LayerNormOptions({channels}).eps(1e-5));
}

ResnetBlockImpl::ResnetBlockImpl(int64_t in_channels, int64_t out_channels) {
  norm1 = register_module("norm1", make_layer_norm(in_channels));
  conv1 = register_module("conv1", torch::nn::Linear(in_channels, out_channels));
  norm2 = register_module("norm2", make_layer_norm(out_channels));
  conv2 = register_module("conv2", torch::nn::Linear(out_channels, out_channels));
  if (in_channels != out_channels)
    nin_shortcut = register_module("nin_shortcut", torch::nn::Linear(in_channels, out_channels));
}

torch::Tensor ResnetBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = conv2(norm2(conv1(norm1(x))));
  return (nin_shortcut ? nin_shortcut(x) : x) + h;
}

ResnetLevelImpl::ResnetLevelImpl(const std::vector<std::pair<int64_t, int64_t>>& widths) {
  block = register_module("block", torch::nn::ModuleList());
  for (const auto& [in, out] : widths) block->push_back(ResnetBlock(in, out));
}

torch::Tensor ResnetLevelImpl::forward(torch::Tensor x) {
  for (const auto& b : *block) x = b->as<ResnetBlockImpl>()->forward(x);
  return x;
}

UnusedMidImpl::UnusedMidImpl(int64_t channels) {
  block_1 = register_module("block_1", ResnetBlock(channels, channels));
  block_2 = register_module("block_2", ResnetBlock(channels, channels));
}

AttentionImpl::AttentionImpl(int64_t dim, int64_t heads)
    : num_heads(heads), scale(std::pow(static_cast<double>(dim / heads), -0.5)) {
  qkv = register_module("qkv", torch::nn::Linear(torch::nn::LinearOptions(dim, 3 * dim).bias(true)));
  proj = register_module("proj", torch::nn::Linear(dim, dim));
}

torch::Tensor AttentionImpl::forward(const torch::Tensor& x) {
  const int64_t b = x.size(0), n = x.size(1), c = x.size(2);
  auto parts = qkv(x).reshape({b, n, 3, num_heads, c / num_heads}).permute({2, 0, 3, 1, 4}).unbind(0);
  torch::Tensor attn = torch::matmul(parts[0], parts[1].transpose(-2, -1)) * scale;
  attn = attn.softmax(-1);
  return proj(torch::matmul(attn, parts[2]).transpose(1, 2).reshape({b, n, c}));
}

MlpImpl::MlpImpl(int64_t dim, int64_t hidden) {
  fc1 = register_module("fc1", torch::nn::Linear(dim, hidden));
  fc2 = register_module("fc2", torch::nn::Linear(hidden, dim));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) { return fc2(torch::gelu(fc1(x))); }

TransformerBlockImpl::TransformerBlockImpl(int64_t dim, int64_t heads, double mlp_ratio) {
  norm1 = register_module("norm1", make_layer_norm(dim));
  attn = register_module("attn", Attention(dim, heads));
  norm2 = register_module("norm2", make_layer_norm(dim));
  mlp = register_module("mlp", Mlp(dim, static_cast<int64_t>(dim * mlp_ratio)));
}

// torch::dropout's computation with its mask drawn on the CPU in float32
// whatever h's placement, so float64 and GPU training drop what a float32
// CPU run drops.
torch::Tensor TransformerBlockImpl::dropped(const torch::Tensor& h) const {
  if (residual_dropout <= 0.0 || !is_training()) return h;
  const double keep = 1.0 - residual_dropout;
  return h * torch::empty(h.sizes()).bernoulli_(keep).div_(keep).to(h.options());
}

torch::Tensor TransformerBlockImpl::forward(torch::Tensor x) {
  x = x + dropped(attn(norm1(x)));
  return x + dropped(mlp(norm2(x)));
}

LinearIdentityLinearImpl::LinearIdentityLinearImpl(int64_t in, int64_t mid, int64_t out) {
  // Slot "1" is the parameterless activation, so the Linears are "0" and "2".
  first = register_module("0", torch::nn::Linear(in, mid));
  second = register_module("2", torch::nn::Linear(mid, out));
}

torch::Tensor LinearIdentityLinearImpl::forward(const torch::Tensor& x) { return second(first(x)); }

TransformerEncoderImpl::TransformerEncoderImpl(int64_t dim, int64_t depth, int64_t heads, int64_t num_frames) {
  pos_embedding = register_parameter("pos_embedding", torch::randn({1, num_frames, dim}));
  linear = register_module("linear", torch::nn::Linear(dim, dim));
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < depth; ++i) blocks->push_back(TransformerBlock(dim, heads));
  norm = register_module("norm", make_layer_norm(dim));
  out = register_module("out", LinearIdentityLinear(dim, dim, dim));
  init_transformer_weights(*this);
}

torch::Tensor add_positional_table(const torch::Tensor& x, const torch::Tensor& table) {
  const int64_t frames = x.size(1);
  if (frames == table.size(1)) return x + table;
  TORCH_CHECK(frames < table.size(1), "sequence of ", frames, " frames is longer than the positional table");
  return x + table.select(1, frames).unsqueeze(1);
}

torch::Tensor TransformerEncoderImpl::forward(torch::Tensor x) {
  x = add_positional_table(linear(x), pos_embedding);
  for (const auto& b : *blocks) x = b->as<TransformerBlockImpl>()->forward(x);
  return out(norm(x));
}

namespace {
thread_local int weights_from_file_scopes = 0;
}

WeightsFromFileScope::WeightsFromFileScope() { ++weights_from_file_scopes; }
WeightsFromFileScope::~WeightsFromFileScope() { --weights_from_file_scopes; }

void init_transformer_weights(torch::nn::Module& module) {
  if (weights_from_file_scopes > 0) return;
  torch::NoGradGuard no_grad;
  for (auto& child : module.modules(/*include_self=*/false)) {
    if (auto* linear = child->as<torch::nn::LinearImpl>()) {
      torch::nn::init::xavier_uniform_(linear->weight);
      if (linear->bias.defined()) linear->bias.zero_();
    } else if (auto* ln = child->as<torch::nn::LayerNormImpl>()) {
      ln->weight.fill_(1.0);
      ln->bias.zero_();
    }
  }
}

}  // namespace c2g2::model
