#include "synthetic/procedural_gesture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "synthetic/random.h"
#include "synthetic/upper_body_rig.h"

namespace c2g2 {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Stroke phases, seconds around the onset: the drop is much faster than the
// lift so that the wrist's speed peaks on the onset, not in the preparation.
constexpr double kPreparation = 0.42;
constexpr double kHalfStroke = 0.07;
constexpr double kShapeHold = 0.35;  // a hand shape outlasts its stroke by this
constexpr double kShapeRelease = 0.35;
constexpr double kPhraseRise = 0.45;     // arms into gesture space before a phrase
constexpr double kPhraseFallDelay = 0.15;
constexpr double kPhraseFall = 0.5;      // and back to rest after it

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// 0 → 1 over the preparation, 1 → 0 across the stroke centred on τ = 0.
double beat_profile(double tau) {
  if (tau <= -kHalfStroke) return smoothstep((tau + kPreparation) / (kPreparation - kHalfStroke));
  return 1.0 - smoothstep((tau + kHalfStroke) / (2 * kHalfStroke));
}

// How much a stroke's shape and offset govern the hand at τ.
double stroke_envelope(double tau) {
  if (tau < 0) return smoothstep((tau + kPreparation) / (kPreparation - kHalfStroke));
  return 1.0 - smoothstep((tau - kShapeHold) / kShapeRelease);
}

// A nod: down and back up over 0.4 s, deepest just after the onset.
double nod_profile(double tau) {
  const double x = (tau + 0.05) / 0.4;
  if (x <= 0 || x >= 1) return 0.0;
  const double s = std::sin(kPi * x);
  return s * s;
}

// Per-joint finger flexion (radians) of each shape; + closes the hand.
std::array<double, kFingerCount> shape_curl(HandShape shape) {
  switch (shape) {
    case HandShape::kOpenPalm: return {-0.35, -0.35, -0.3, -0.3, -0.3};
    case HandShape::kPointing: return {-0.4, 0.6, 0.6, 0.6, 0.3};
    case HandShape::kPrecision: return {0.45, -0.1, -0.2, -0.15, 0.45};
    case HandShape::kFist: return {0.7, 0.7, 0.7, 0.7, 0.4};
    case HandShape::kRelaxed: break;
  }
  return {0.1, 0.1, 0.12, 0.12, 0.05};
}

// RMS of the speech around each frame time, scaled so the loudest frame is 1.
std::vector<double> frame_loudness(const Waveform& audio, int64_t frames) {
  std::vector<double> rms(static_cast<size_t>(frames), 0.0);
  const double samples_per_frame = static_cast<double>(audio.sample_rate) / kMotionFps;
  for (int64_t f = 0; f < frames; ++f) {
    const int64_t centre = static_cast<int64_t>(std::llround(f * samples_per_frame));
    const int64_t lo = std::max<int64_t>(0, centre - static_cast<int64_t>(samples_per_frame / 2));
    const int64_t hi = std::min<int64_t>(audio.size(), centre + static_cast<int64_t>(samples_per_frame / 2));
    double sum = 0;
    for (int64_t i = lo; i < hi; ++i) sum += double(audio.samples[i]) * audio.samples[i];
    rms[f] = hi > lo ? std::sqrt(sum / double(hi - lo)) : 0.0;
  }
  const double peak = *std::max_element(rms.begin(), rms.end());
  if (peak > 0)
    for (double& r : rms) r /= peak;
  return rms;
}

// 1 while speaking, 0 in pauses of kRestPauseSeconds or more, smooth between.
double phrase_activation(const std::vector<SpeechPause>& rests, double duration, double t) {
  double a = 1.0;
  for (const SpeechPause& p : rests) {
    const double fall = smoothstep((t - p.start_s - kPhraseFallDelay) / kPhraseFall);
    const double rise = smoothstep((t - (p.end_s - kPhraseRise)) / kPhraseRise);
    const bool leading = p.start_s <= 0.0, trailing = p.end_s >= duration;
    a = std::min(a, leading ? rise : trailing ? 1.0 - fall : std::max(1.0 - fall, rise));
  }
  return a;
}

std::vector<GestureStroke> plan_strokes(const SynthesizedSpeech& speech, const GestureStyle& style,
                                        const std::vector<double>& loudness, SyntheticRng& rng) {
  std::vector<GestureStroke> strokes;
  double last = -1e9;
  for (const SyllableOnset& s : speech.syllables) {
    const bool wanted = s.stressed || rng.chance(style.unstressed_beat_share);
    if (!wanted || s.time_s - last < style.min_stroke_interval_s) continue;
    GestureStroke g;
    g.time_s = s.time_s;
    const size_t f = std::min(loudness.size() - 1, static_cast<size_t>(std::llround(s.time_s * kMotionFps)));
    g.amplitude = style.amplitude * (0.45 + 0.55 * loudness[f]);
    if (rng.chance(style.two_handed_share)) {
      g.left = g.right = true;
    } else {
      const bool preferred = rng.chance(style.preferred_hand_share);
      g.right = preferred == style.right_handed;
      g.left = !g.right;
    }
    g.shape = style.palette[rng.index(style.palette.size())];
    strokes.push_back(g);
    last = s.time_s;
  }
  return strokes;
}

struct StrokeOffset {
  double abduct, raise;
};

// The pose of one arm at time t: gesture-space hold, beats, shape and offset.
ArmPose arm_pose(const std::vector<GestureStroke>& strokes, const std::vector<StrokeOffset>& offsets, bool left,
                 double hold, double breathe, double t) {
  ArmPose arm;
  arm.curl = shape_curl(HandShape::kRelaxed);
  double abduct = 0.0, raise = 0.0, beat = 0.0;
  for (size_t k = 0; k < strokes.size(); ++k) {
    const GestureStroke& s = strokes[k];
    if (!(left ? s.left : s.right)) continue;
    const double tau = t - s.time_s;
    if (tau < -kPreparation || tau > kShapeHold + kShapeRelease) continue;
    const double w = stroke_envelope(tau);
    // Later strokes take over from earlier ones: continuous, no summing up.
    const std::array<double, kFingerCount> target = shape_curl(s.shape);
    for (int i = 0; i < kFingerCount; ++i) arm.curl[i] += w * (target[i] - arm.curl[i]);
    abduct += w * (offsets[k].abduct - abduct);
    raise += w * (offsets[k].raise - raise);
    beat = std::max(beat, s.amplitude * beat_profile(tau));
  }
  arm.raise = hold * 0.5 + raise + 0.6 * beat + breathe;
  arm.abduct = hold * 0.1 + abduct;
  arm.elbow = hold * 0.4 + 0.9 * beat;
  arm.wrist = 0.25 * beat - 0.1 * hold;
  return arm;
}

}  // namespace

GestureTrack generate_gestures(const SynthesizedSpeech& speech, const SyntheticSpeaker& speaker, uint64_t seed) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedExpressive);
  if (static_cast<int>(speaker.bone_lengths.size()) != spec.bone_count())
    fail(ErrorCode::kInvalidArgument, "generate_gestures: speaker '" + speaker.name + "' needs 42 bone lengths");
  if (speaker.style.palette.empty())
    fail(ErrorCode::kInvalidArgument, "generate_gestures: speaker '" + speaker.name + "' has no hand shapes");
  const double duration = speech.waveform.duration_seconds();
  const int64_t frames = static_cast<int64_t>(std::ceil(duration * kMotionFps));
  if (frames < 2) fail(ErrorCode::kInvalidArgument, "generate_gestures: speech shorter than two frames");

  SyntheticRng rng(seed);
  const std::vector<double> loudness = frame_loudness(speech.waveform, frames);
  GestureTrack track;
  track.strokes = plan_strokes(speech, speaker.style, loudness, rng);
  std::vector<StrokeOffset> offsets;
  for (size_t k = 0; k < track.strokes.size(); ++k)
    offsets.push_back({rng.uniform(-0.5, 1.0) * speaker.style.lateral_spread, rng.uniform(-0.15, 0.25)});
  std::vector<SpeechPause> rests;
  for (const SpeechPause& p : speech.pauses)
    if (p.end_s - p.start_s >= kRestPauseSeconds) rests.push_back(p);
  std::array<double, 4> phase{};
  for (double& p : phase) p = rng.uniform(0, 2 * kPi);

  const UpperBodyRig rig(spec);
  const size_t width = static_cast<size_t>(spec.dir_vec_width());
  track.real.skeleton = SkeletonKind::kTedExpressive;
  track.real.representation = DirRepresentation::kRealLength;
  track.real.fps = kMotionFps;
  track.real.frames = frames;
  track.real.dirs.resize(static_cast<size_t>(frames) * width);
  const bool right_preferred = speaker.style.right_handed;
  for (int64_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / kMotionFps;
    const double active = phrase_activation(rests, duration, t);
    const double breathe = 0.012 * std::sin(2 * kPi * 0.25 * t + phase[0]);
    BodyPose pose;
    pose.spine_pitch = 0.03 * active + 0.015 * std::sin(2 * kPi * 0.11 * t + phase[1]);
    pose.spine_roll = 0.02 * std::sin(2 * kPi * 0.07 * t + phase[2]);
    pose.head_yaw = 0.1 * std::sin(2 * kPi * 0.09 * t + phase[3]);
    for (const SyllableOnset& s : speech.syllables) {
      if (!s.stressed) continue;
      const size_t lf = std::min(loudness.size() - 1, static_cast<size_t>(std::llround(s.time_s * kMotionFps)));
      pose.head_pitch += speaker.style.nod_amount * (0.4 + 0.6 * loudness[lf]) * nod_profile(t - s.time_s);
    }
    // The free arm stays lower than the gesturing one.
    pose.left = arm_pose(track.strokes, offsets, true, active * (right_preferred ? 0.5 : 1.0), breathe, t);
    pose.right = arm_pose(track.strokes, offsets, false, active * (right_preferred ? 1.0 : 0.5), breathe, t);
    float* out = track.real.dirs.data() + static_cast<size_t>(f) * width;
    rig.unit_directions(pose, out);
    for (int b = 0; b < spec.bone_count(); ++b)
      for (int k = 0; k < 3; ++k) out[3 * b + k] *= speaker.bone_lengths[b];
  }
  track.real.provenance = {{"source", "c2g2 synthetic corpus (procedural, not motion capture)"},
                           {"speaker", speaker.name}};
  track.unit = track.real;
  track.unit.representation = DirRepresentation::kUnit;
  normalise_bones(spec, track.unit.dirs.data(), frames);
  return track;
}

}  // namespace c2g2
