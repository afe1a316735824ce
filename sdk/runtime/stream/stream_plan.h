// A live stream's options (c2g2_stream_options), checked once against the
// model into the plan the stream trusts. Torch-free.
#pragma once

#include <cstdint>
#include <optional>

#include "core/limits.h"
#include "io/model_pack_manifest.h"
#include "sampler/generation_plan.h"

namespace c2g2 {

struct StreamOptions {
  // Speech heard past the start of the newest frames before a hop computes
  // them, in seconds: 0 (the lowest latency: a hop waits for its own frames'
  // speech) up to kMaxStreamLookaheadSeconds.
  double lookahead_seconds = kDefaultStreamLookaheadSeconds;
  // Frames one hop emits (1 .. kMaxStreamHopFrames); 0 = the default.
  int64_t hop_frames = 0;
  // DDIM steps per hop; 0 = kDefaultStreamSteps. Streams sample with DDIM.
  int64_t steps = 0;
  std::optional<double> ddim_eta;        // empty = the pack's
  std::optional<double> guidance_scale;  // empty = the model's
  std::optional<uint64_t> seed;          // empty = the pack's
  int threads = 1;                       // compute threads of the hops; 0 = all cores
  bool fast_kernels = true;
  std::optional<sampler::kernels::Isa> isa;  // empty = the CPU's, capped by $C2G2_ISA
  std::optional<sampler::kernels::Precision> precision;  // empty = $C2G2_PRECISION, else float32
  ComputeDevice device = ComputeDevice::kCpu;
  double history_seconds = kDefaultStreamHistorySeconds;
  // Frames on each side of a keyframe that lead into and out of it.
  int64_t keyframe_radius = kDefaultPinRadius;
};

struct StreamPlan {
  GenerationPlan generation;  // DDIM, steps, eta, guidance, seed, threads, kernels
  int64_t hop_frames = kDefaultStreamHopFrames;
  // A hop waits for this many 16 kHz samples past the start of its first
  // frame, and at least for its own frames' speech.
  int64_t lookahead_samples = 0;
  // A hop's window ends this far past the frames emitted: over the speech it
  // waited for, and kStreamGuessFrames or more beyond its own frames, sampled
  // with silence where no speech has come, so that the next hop has a guess
  // to blend from (gesture_stream.cpp).
  int64_t window_reach = 0;
  int64_t history_frames = 0;
  // A hop's first blend_frames new frames are blended from the guess the hop
  // before made of them (gesture_stream.cpp).
  int64_t blend_frames = kStreamBlendFrames;
  // Each DDIM step of a hop but the last runs this many times (RePaint
  // resampling, sampler/ddim_sampler.h), so the new frames agree with the kept
  // ones where they meet; the hop's network evaluations grow about as much.
  // Resampled hops blend over kStreamResampledBlendFrames (core/limits.h says which).
  int64_t repaint_passes = 1;
  double latency_seconds() const;  // from a frame's first sample to the hop that computes it, compute aside
};


// Throws kInvalidArgument naming the option at fault.
StreamPlan plan_stream(const ModelPackManifest& manifest, const StreamOptions& options);

}  // namespace c2g2
