// The ranges every generation option and every value that enters the SDK is
// checked against, in one place: the plan (sampler/generation_plan.h) checks
// the options, c2g2_model_option_limits reports them, and the CLI's and the
// viewer's controls take them from there; the readers of packs, motions,
// speakers and speech check the value bounds below.
#pragma once

#include <cstdint>

namespace c2g2 {

constexpr int64_t kMaxSamplerSteps = 100000;  // DDPM re-spaces its schedule to any count up to this
constexpr int64_t kDefaultDdimSteps = 50;      // unless the pack's sampler_defaults choose DDIM
constexpr double kMaxDdimEta = 1.0;
constexpr double kMaxGuidanceScale = 100.0;
constexpr int64_t kMinPinRadius = 1;
constexpr int64_t kMaxPinRadius = 60;
constexpr int64_t kDefaultPinRadius = 8;  // about half a second at 15 fps
constexpr int kMaxThreads = 1024;
// Data-parallel training (c2g2 train --nproc-per-node, training/data_parallel.h).
constexpr int kMaxTrainingRanks = 4096;
constexpr int kMaxTrainingProcessesPerNode = 256;
constexpr double kMinTrainingTimeoutSeconds = 1.0;
constexpr double kMaxTrainingTimeoutSeconds = 24 * 3600.0;
constexpr double kDefaultTrainingTimeoutSeconds = 120.0;

// Live streams (stream/stream_plan.h). A hop emits hop frames and may look
// lookahead frames further into the speech; together they fit in one window
// stride (30 frames, 2 s), since each window starts from 4 emitted frames.
constexpr int64_t kMaxStreamHopFrames = 30;
constexpr int64_t kDefaultStreamHopFrames = 2;      // 133 ms at 15 fps
constexpr double kMaxStreamLookaheadSeconds = 2.0;  // the frames a window holds beyond its seed
constexpr double kDefaultStreamLookaheadSeconds = 0.5;
constexpr int64_t kDefaultStreamSteps = 10;         // DDIM steps per hop
constexpr int64_t kStreamGuessFrames = 7;          // a window's frames past the hop it emits, at least
constexpr int64_t kStreamBlendFrames = 8;          // a hop's frames blended from the hop before's guess
// Hops of kMinStreamResampledHopFrames or more at look-aheads up to
// kMaxStreamResampledLookaheadSeconds resample each DDIM step but the last
// (RePaint, kStreamRepaintPasses passes) and blend over fewer frames.
constexpr int64_t kStreamRepaintPasses = 2;
constexpr int64_t kStreamResampledBlendFrames = 5;
constexpr int64_t kMinStreamResampledHopFrames = 2;
constexpr int64_t kMaxStreamResampledHopFrames = 3;  // longer hops' joins exceed the offline p99 when resampled
constexpr double kMaxStreamResampledLookaheadSeconds = 1.0;
constexpr int64_t kStreamStartBlendFrames = 4;     // the first hop's, from the rest pose or the start poses
constexpr int64_t kMaxStreamStartFrames = 4;       // start poses a stream continues from (the model's seed)
constexpr size_t kMaxStreamKeyframes = 10000;  // waiting to be reached
constexpr size_t kMaxStreamEvents = 1024;      // waiting to be taken
constexpr size_t kMaxStreamsProcessedTogether = 1024;  // c2g2_streams_process
// Markers an exported animation takes from a caller (c2g2_export_options).
constexpr size_t kMaxExportMarkers = 100000;
constexpr size_t kMaxMarkerTextBytes = 256;    // a marker's kind or label
constexpr double kMaxMarkerSeconds = 24 * 3600.0;
// Poses stay readable this long after they were emitted.
constexpr double kMinStreamHistorySeconds = 3.0;
constexpr double kMaxStreamHistorySeconds = 24 * 3600.0;
constexpr double kDefaultStreamHistorySeconds = 60.0;

// Value bounds. Each is far beyond any real value and far below where float32
// arithmetic overflows, so a damaged or hostile value is refused where it
// enters instead of turning into NaN motion after the whole sampling.

// A unit-space bone vector that steers the model (seed poses, pins, the mean
// pose): the model's own vectors are about 1 long (the shipped pack's mean
// pose: 0.6 to 1).
constexpr double kMaxDirectionLength = 10.0;
// A real-length bone vector (speaker profiles and reference frames), in
// metres: no human bone is 10 m, and a reference given in centimetres is
// refused instead of being read as a giant.
constexpr double kMaxBoneLength = 10.0;
// Below this a bone vector has no direction (pins, speaker bones).
constexpr double kMinBoneVectorLength = 1e-6;
// A motion's frame rate, so that every key time frame / fps is finite and
// keys stay at least 1 ms apart.
constexpr double kMinMotionFps = 1.0;
constexpr double kMaxMotionFps = 1000.0;
// A weight or buffer of a model pack: the shipped pack's largest is 4.3; a
// bit flip in the top exponent bit of a typical weight gives 1e30 and more.
constexpr double kMaxWeightMagnitude = 1e10;
// A 16 kHz speech sample given to a run: the loaders clip decoded audio to
// [-1, 1], and resampling overshoots that by a few percent near clipping.
constexpr double kMaxSpeechSample = 4.0;
// Retargeting's proportion fit (retarget/proportion_fit.h), automatic unless
// switched: it applies where a character's arm length per shoulder width is
// shorter than the generated skeleton's by more than this fraction. The
// mannequin is within 1% of it; game characters with short arms, such as the
// Quaternius superhero, are 29% short; realistic rigs whose arm joints sit
// inside the shoulder read as longer (up to 36%) and are left alone.
constexpr double kProportionTolerance = 0.15;

}  // namespace c2g2
