#include "stream/stream_plan.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "core/number_text.h"
#include "sampler/take_layout.h"

namespace c2g2 {
StreamPlan plan_stream(const ModelPackManifest& manifest, const StreamOptions& options) {
  require_trained_diffusion(manifest, "model pack '" + manifest.name + "'");
  StreamPlan plan;
  if (options.hop_frames < 0 || options.hop_frames > kMaxStreamHopFrames)
    fail(ErrorCode::kInvalidArgument, "hop_frames " + std::to_string(options.hop_frames) + " is outside 0 .. " +
                                          std::to_string(kMaxStreamHopFrames) + " (0 = the default, " +
                                          std::to_string(kDefaultStreamHopFrames) + ")");
  plan.hop_frames = options.hop_frames ? options.hop_frames : kDefaultStreamHopFrames;
  if (!std::isfinite(options.lookahead_seconds) || options.lookahead_seconds < 0 ||
      options.lookahead_seconds > kMaxStreamLookaheadSeconds)
    fail(ErrorCode::kInvalidArgument, "lookahead " + short_number(options.lookahead_seconds) + " s is outside 0 .. " +
                                          short_number(kMaxStreamLookaheadSeconds) + " s");
  plan.lookahead_samples = std::llround(options.lookahead_seconds * kSpeechSampleRate);
  const int64_t heard_frames = (plan.lookahead_samples * kMotionFps + kSpeechSampleRate - 1) / kSpeechSampleRate;
  plan.window_reach = std::min(sampler::kStrideFrames, std::max(heard_frames, plan.hop_frames + kStreamGuessFrames));
  if (plan.hop_frames >= kMinStreamResampledHopFrames && plan.hop_frames <= kMaxStreamResampledHopFrames &&
      options.lookahead_seconds <= kMaxStreamResampledLookaheadSeconds) {
    plan.repaint_passes = kStreamRepaintPasses;
    plan.blend_frames = kStreamResampledBlendFrames;
  }
  if (!std::isfinite(options.history_seconds) || options.history_seconds < kMinStreamHistorySeconds ||
      options.history_seconds > kMaxStreamHistorySeconds)
    fail(ErrorCode::kInvalidArgument, "history " + short_number(options.history_seconds) + " s is outside " +
                                          short_number(kMinStreamHistorySeconds) + " .. " +
                                          short_number(kMaxStreamHistorySeconds) + " s");
  plan.history_frames = static_cast<int64_t>(std::ceil(options.history_seconds * kMotionFps));
  if (options.steps < 0)
    fail(ErrorCode::kInvalidArgument, "steps " + std::to_string(options.steps) + " is negative (0 = the default, " +
                                          std::to_string(kDefaultStreamSteps) + ")");
  GenerationOptions generation;
  generation.sampler = SamplerKind::kDdim;
  generation.steps = options.steps ? options.steps : kDefaultStreamSteps;
  generation.ddim_eta = options.ddim_eta;
  generation.guidance_scale = options.guidance_scale;
  generation.seed = options.seed;
  generation.threads = options.threads;
  generation.fast_kernels = options.fast_kernels;
  generation.isa = options.isa;
  generation.device = options.device;
  generation.precision = options.precision;
  generation.pin_radius = options.keyframe_radius;
  plan.generation = plan_generation(manifest, /*has_speaker_decoder=*/false, generation, 0);
  return plan;
}

double StreamPlan::latency_seconds() const {
  return std::max(double(lookahead_samples) / kSpeechSampleRate, double(hop_frames) / kMotionFps);
}

}  // namespace c2g2
