#include "sampler/fast_noise_predictor.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

#include "core/error.h"
#include "model/noise_predictor.h"
#include "sampler/generation_plan.h"

namespace c2g2::sampler {
namespace {

using kernels::AlignedFloats;
using kernels::Epilogue;
using kernels::kPanel;
using kernels::PackedLinear;

struct Range {
  int64_t begin, end;
};

// Part `index` of `parts` near-equal parts of [0, count).
Range split(int64_t count, int64_t parts, int64_t index) {
  return {count * index / parts, count * (index + 1) / parts};
}

torch::Tensor host_floats(const torch::Tensor& t) { return t.detach().to(torch::kCPU, torch::kFloat).contiguous(); }

// A layer to pack, collected first so that all of them go into one block.
struct LayerSource {
  torch::Tensor weight, bias;  // host float copies (or the parameters themselves)
  int64_t k_begin, k_count;
  PackedLinear* dest;
};

LayerSource source(const torch::nn::Linear& linear, PackedLinear* dest) {
  const torch::Tensor w = host_floats(linear->weight);
  return {w, host_floats(linear->bias), 0, w.size(1), dest};
}

AlignedFloats copy_floats(const torch::Tensor& t) {
  const torch::Tensor c = host_floats(t);
  AlignedFloats out(c.numel());
  std::memcpy(out.data(), c.data_ptr<float>(), sizeof(float) * c.numel());
  return out;
}

}  // namespace

FastNoisePredictor::FastNoisePredictor(const model::NoisePredictorImpl& net, const FastNoisePredictorOptions& options)
    : kernels_(kernels::select_kernels(options.isa)),
      team_(resolved_threads(options.threads)) {
  sites_.resize(team_.size());
  using kernels::Precision;
  if (options.precision == Precision::kBf16 && kernels::onednn_runs(kernels_.isa, Precision::kBf16)) {
    precision_ = Precision::kBf16;
    onednn_ = true;
  } else {
    onednn_ = options.onednn && kernels::onednn_runs(kernels_.isa, Precision::kFp32);
  }
  hand_gelu_ = precision_ == Precision::kFp32 && kernels_.isa == kernels::Isa::kAvx2;
  auto norm = [](const torch::nn::LayerNorm& ln) {
    return Norm{copy_floats(ln->weight), copy_floats(ln->bias), static_cast<float>(ln->options.eps())};
  };
  std::vector<LayerSource> layers;
  blocks_.reserve(net.blocks->size() + net.decoder_blocks->size());  // layers point into it
  auto add_blocks = [&](const torch::nn::ModuleList& list) {
    for (const auto& m : *list) {
      const auto& b = *m->as<model::TransformerBlockImpl>();
      Block& block = blocks_.emplace_back(Block{norm(b.norm1), norm(b.norm2), {}, {}, {}, {}});
      layers.push_back(source(b.attn->qkv, &block.qkv));
      layers.push_back(source(b.attn->proj, &block.proj));
      layers.push_back(source(b.mlp->fc1, &block.fc1));
      layers.push_back(source(b.mlp->fc2, &block.fc2));
      heads_ = b.attn->num_heads;
      scale_ = static_cast<float>(b.attn->scale);
    }
  };
  add_blocks(net.blocks);
  encoder_depth_ = blocks_.size();
  add_blocks(net.decoder_blocks);
  mid_norm_ = norm(net.norm);
  final_norm_ = norm(net.decoder_norm);
  layers.push_back(source(net.out->first, &head_first_));
  layers.push_back(source(net.out->second, &head_second_));

  // The first Linear splits by input columns: [x_t | β, sin β, cos β | context].
  const torch::Tensor w = host_floats(net.linear->weight), bias = host_floats(net.linear->bias);
  width_ = w.size(0);
  latent_ = net.out->second->weight.size(0);
  context_ = w.size(1) - latent_ - 3;
  frames_ = net.pos_embedding.size(1);
  head_dim_ = width_ / std::max<int64_t>(heads_, 1);
  if (blocks_.empty() || context_ < 0 || head_dim_ * heads_ != width_ || head_dim_ % kPanel != 0 ||
      head_dim_ > kernels::kMaxHeadDim || frames_ > kernels::kMaxFrames)
    fail(ErrorCode::kModelIncompatible,
         "fast noise predictor: unsupported shape (" + std::to_string(heads_) + " heads of " +
             std::to_string(head_dim_) + ", " + std::to_string(frames_) + " frames)");
  layers.push_back({w, torch::Tensor(), 0, latent_, &in_latent_});
  layers.push_back({w, bias, latent_ + 3, context_, &in_context_});

  int64_t total = 0;
  for (const auto& l : layers) total += kernels::packed_floats(l.weight.size(0), l.k_count);
  weights_ = AlignedFloats(total);
  float* storage = weights_.data();
  for (const auto& l : layers) {
    *l.dest = kernels::pack_linear(l.weight.data_ptr<float>(), l.weight.size(0), l.weight.size(1), l.k_begin,
                                   l.k_count, l.bias.defined() ? l.bias.data_ptr<float>() : nullptr, storage);
    storage += kernels::packed_floats(l.weight.size(0), l.k_count);
  }
  mlp_width_ = blocks_[0].fc1.out;
  head_width_ = head_first_.out;

  const float* wp = w.data_ptr<float>();
  const int64_t in = w.size(1);
  in_time_ = AlignedFloats(3 * width_);
  for (int64_t c = 0; c < 3; ++c)
    for (int64_t n = 0; n < width_; ++n) in_time_.data()[c * width_ + n] = wp[n * in + latent_ + c];
  pos_ = copy_floats(net.pos_embedding);
}

FastNoisePredictor::~FastNoisePredictor() = default;

void FastNoisePredictor::prepare(const float* context, int64_t samples) {
  if (samples < 1) fail(ErrorCode::kInvalidArgument, "fast noise predictor: empty batch");
  const int64_t rows = samples * frames_;
  if (samples != samples_) {
    samples_ = samples;
    beta_.assign(samples, 0.0f);
    shared_ = AlignedFloats(rows * (width_ + latent_));
    context_part_ = shared_.data();
    raw_ = context_part_ + rows * width_;
    // One group per thread while there are samples for each (no barriers at
    // all); threads beyond that split the columns of one group's layers. For
    // the guided batch of 2 on 2 cores the sample split measured faster than
    // the column split (2.48 against 2.76 ms), which costs ~40 barriers.
    groups_ = static_cast<int>(std::min<int64_t>(team_.size(), samples));
    members_ = static_cast<int>(std::min<int64_t>(team_.size() / groups_, heads_));
    group_activations_.clear();
    group_activations_.resize(groups_);
    for (int g = 0; g < groups_; ++g) {
      const Range r = split(samples, groups_, g);
      const int64_t group_rows = (r.end - r.begin) * frames_;
      GroupActivations& a = group_activations_[g];
      float** slots[] = {&a.x, &a.normed, &a.qkv, &a.attended, &a.mlp, &a.head_mid};
      const int64_t widths[] = {width_, members_ * width_, 3 * width_, width_, mlp_width_, head_width_};
      int64_t total = 0;
      for (int64_t w : widths) total += group_rows * w;
      a.block = AlignedFloats(total);
      float* next = a.block.data();
      for (size_t i = 0; i < std::size(slots); ++i) {
        *slots[i] = next;
        next += group_rows * widths[i];  // widths are multiples of 32: every buffer stays 128-byte aligned
      }
    }
    barriers_.clear();
    for (int g = 0; g < groups_; ++g) barriers_.push_back(std::make_unique<kernels::SpinBarrier>(members_));
  }
  kernels_.gemm(context, context_, rows, in_context_, 0, in_context_.panel_count(), context_part_, width_,
                Epilogue::kStore);
  for (int64_t r = 0; r < rows; ++r) {
    float* row = context_part_ + r * width_;
    const float* pos = pos_.data() + (r % frames_) * width_;
    for (int64_t n = 0; n < width_; ++n) row[n] += pos[n];
  }
}

double FastNoisePredictor::flops(int64_t samples) const {
  const double rows = static_cast<double>(samples * frames_);
  auto linear = [rows](const PackedLinear& w) { return 2.0 * rows * w.in * w.out; };
  double total = linear(in_latent_) + linear(head_first_) + linear(head_second_);
  for (const Block& b : blocks_)
    total += linear(b.qkv) + linear(b.proj) + linear(b.fc1) + linear(b.fc2) +
             4.0 * rows * frames_ * width_;  // q·kᵀ and its product with v, every head
  return total;
}

void FastNoisePredictor::eps(const float* x_t, const float* beta, float* out) {
  if (samples_ == 0) fail(ErrorCode::kInvalidArgument, "fast noise predictor: eps() before prepare()");
  std::copy(beta, beta + samples_, beta_.begin());
  forward({x_t, samples_, out});
}

void FastNoisePredictor::guided_eps(const float* x_t, const float* beta, float guidance, float* eps_out,
                                    float* raw_out) {
  if (samples_ == 0 || samples_ % 2 != 0)
    fail(ErrorCode::kInvalidArgument, "fast noise predictor: guided_eps() needs a prepared [uncond; cond] batch");
  const int64_t half = samples_ / 2;
  std::copy(beta, beta + half, beta_.begin());
  std::copy(beta, beta + half, beta_.begin() + half);
  float* raw = raw_out ? raw_out : raw_;
  forward({x_t, half, raw});
  const int64_t n = half * frames_ * latent_;
  const float* e_u = raw;
  const float* e_c = raw + n;
  for (int64_t i = 0; i < n; ++i) eps_out[i] = e_u[i] + guidance * (e_c[i] - e_u[i]);
}

const kernels::OnednnWeights& FastNoisePredictor::onednn_weights(const PackedLinear& w, int64_t panel_begin,
                                                                  int64_t panel_end, int64_t rows) {
  std::lock_guard<std::mutex> lock(onednn_mutex_);
  auto& slot = onednn_weights_[{&w, panel_begin, panel_end}];
  if (!slot) slot = std::make_unique<kernels::OnednnWeights>(w, panel_begin, panel_end, rows, precision_);
  return *slot;
}

void FastNoisePredictor::gemm(int thread, const float* a, int64_t lda, int64_t rows, const PackedLinear& w,
                              int64_t panel_begin, int64_t panel_end, float* c, int64_t ldc, Epilogue epilogue) {
  if (panel_begin >= panel_end) return;
  if (!onednn_ || (hand_gelu_ && epilogue == Epilogue::kGelu)) {
    kernels_.gemm(a, lda, rows, w, panel_begin, panel_end, c, ldc, epilogue);
    return;
  }
  Sites& sites = sites_[thread];
  if (sites.next == sites.gemms.size())
    sites.gemms.emplace_back(onednn_weights(w, panel_begin, panel_end, rows), rows, lda, ldc, epilogue);
  else if (!sites.gemms[sites.next].fits(w, panel_begin, panel_end, rows, lda, ldc, epilogue))
    sites.gemms[sites.next] =
        kernels::OnednnGemm(onednn_weights(w, panel_begin, panel_end, rows), rows, lda, ldc, epilogue);
  sites.gemms[sites.next++].run(a, c + panel_begin * kPanel);
}

void FastNoisePredictor::forward(const Pass& pass) {
  auto job = [this, &pass](int thread) { run_member(thread, pass); };
  team_.run(job);
}

void FastNoisePredictor::layer_norm(const Norm& norm, const float* x, int64_t rows, float* y) const {
  kernels_.layer_norm(x, rows, width_, norm.gamma.data(), norm.beta.data(), norm.eps, y);
}

// The whole network for one member of one group. Members of a group write
// disjoint columns of the shared activations and meet at the group barrier
// wherever a layer needs every column of the previous one.
void FastNoisePredictor::run_member(int thread, const Pass& pass) {
  const int group = thread / members_, member = thread % members_;
  if (group >= groups_) return;
  const Range samples = split(samples_, groups_, group);
  const int64_t rows = (samples.end - samples.begin) * frames_, first_row = samples.begin * frames_;
  auto columns = [&](const PackedLinear& w) { return split(w.panel_count(), members_, member); };
  const Range heads = split(heads_, members_, member);
  const int64_t panels_per_head = head_dim_ / kPanel, width_panels = width_ / kPanel;
  kernels::SpinBarrier& barrier = *barriers_[group];
  sites_[thread].next = 0;

  const GroupActivations& a = group_activations_[group];
  float* x = a.x;
  float* normed = a.normed + member * rows * width_;
  float* qkv = a.qkv;
  float* attended = a.attended;
  float* mlp = a.mlp;
  float* head_mid = a.head_mid;

  // Input layer: the prepared context part, the β features, then + x_t·W_xᵀ.
  const Range in_cols = columns(in_latent_);
  for (int64_t s = samples.begin; s < samples.end; ++s) {
    const float b = beta_[s], sin_b = std::sin(b), cos_b = std::cos(b);
    const float* wt = in_time_.data();
    for (int64_t f = 0; f < frames_; ++f) {
      const int64_t row = s * frames_ + f;
      float* out = x + (row - first_row) * width_;
      const float* ctx = context_part_ + row * width_;
      for (int64_t n = in_cols.begin * kPanel; n < in_cols.end * kPanel; ++n)
        out[n] = ctx[n] + (b * wt[n] + sin_b * wt[width_ + n] + cos_b * wt[2 * width_ + n]);
    }
    gemm(thread, pass.x_t + (s % pass.x_t_samples) * frames_ * latent_, latent_, frames_, in_latent_, in_cols.begin,
         in_cols.end, x + (s - samples.begin) * frames_ * width_, width_, Epilogue::kAccumulate);
  }
  barrier.arrive_and_wait();

  for (size_t i = 0; i <= blocks_.size(); ++i) {
    if (i == encoder_depth_) {  // the LN between the encoder and decoder blocks
      const Range r = split(rows, members_, member);
      layer_norm(mid_norm_, x + r.begin * width_, r.end - r.begin, x + r.begin * width_);
      barrier.arrive_and_wait();
    }
    if (i == blocks_.size()) break;
    const Block& block = blocks_[i];
    // Attention: this member's heads, from q/k/v columns it computes itself.
    layer_norm(block.norm1, x, rows, normed);
    if (members_ == 1)  // all of q, k and v in one GEMM
      gemm(thread, normed, width_, rows, block.qkv, 0, block.qkv.panel_count(), qkv, 3 * width_, Epilogue::kStore);
    else
      for (int64_t part = 0; part < 3; ++part)
        gemm(thread, normed, width_, rows, block.qkv, part * width_panels + heads.begin * panels_per_head,
             part * width_panels + heads.end * panels_per_head, qkv, 3 * width_, Epilogue::kStore);
    for (int64_t s = 0; s < samples.end - samples.begin; ++s)
      for (int64_t h = heads.begin; h < heads.end; ++h) {
        const float* q = qkv + s * frames_ * 3 * width_ + h * head_dim_;
        kernels_.attention(q, q + width_, q + 2 * width_, 3 * width_, frames_, head_dim_, scale_,
                           attended + s * frames_ * width_ + h * head_dim_, width_);
      }
    barrier.arrive_and_wait();
    const Range proj = columns(block.proj);
    gemm(thread, attended, width_, rows, block.proj, proj.begin, proj.end, x, width_, Epilogue::kAccumulate);
    barrier.arrive_and_wait();

    layer_norm(block.norm2, x, rows, normed);
    const Range fc1 = columns(block.fc1);
    gemm(thread, normed, width_, rows, block.fc1, fc1.begin, fc1.end, mlp, mlp_width_, Epilogue::kGelu);
    barrier.arrive_and_wait();
    const Range fc2 = columns(block.fc2);
    gemm(thread, mlp, mlp_width_, rows, block.fc2, fc2.begin, fc2.end, x, width_, Epilogue::kAccumulate);
    barrier.arrive_and_wait();
  }

  // Head: LN → Linear → (identity) → Linear.
  layer_norm(final_norm_, x, rows, normed);
  const Range first = columns(head_first_);
  gemm(thread, normed, width_, rows, head_first_, first.begin, first.end, head_mid, head_width_, Epilogue::kStore);
  barrier.arrive_and_wait();
  const Range second = columns(head_second_);
  gemm(thread, head_mid, head_width_, rows, head_second_, second.begin, second.end,
                pass.out + first_row * latent_, latent_, Epilogue::kStore);
}

}  // namespace c2g2::sampler
