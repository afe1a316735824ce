#include "synthetic/procedural_gesture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "audio/onset_detection.h"
#include "synthetic/random.h"
#include "synthetic/upper_body_rig.h"

namespace c2g2 {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPhraseRise = 0.45;     // arms into gesture space before a phrase
constexpr double kPhraseFallDelay = 0.15;
constexpr double kPhraseFall = 0.5;      // and back to rest after it
// BC reads the angle change between frames t − 1 and t as frame t's, so the
// hands stop half a frame before the onset for that beat to fall on it.
constexpr double kStopLead = 0.5 / kMotionFps;
// Onsets while the arms are less than this far into gesture space get no stroke.
constexpr double kMinActivation = 0.3;
// Strokes at least this far apart swing their full amplitude.
constexpr double kFullSwingInterval = 0.4;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// Minimum-jerk 0 → 1: speed is zero at both ends and peaks once, mid-way, so
// moving between two stroke poses makes exactly one stop per stroke.
double minimum_jerk(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10 + x * (-15 + 6 * x));
}

// The loudness of the frame nearest `time_s`.
double loudness_at(const std::vector<double>& loudness, double time_s) {
  return loudness[std::min(loudness.size() - 1, static_cast<size_t>(std::llround(time_s * kMotionFps)))];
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

std::vector<GestureStroke> plan_strokes(const std::vector<double>& onsets, const std::vector<SpeechPause>& rests,
                                        double duration, const GestureStyle& style,
                                        const std::vector<double>& loudness, SyntheticRng& rng) {
  std::vector<GestureStroke> strokes;
  double last = -1e9;
  for (double onset : onsets) {
    if (onset - last < style.min_stroke_interval_s || phrase_activation(rests, duration, onset) < kMinActivation)
      continue;
    if (!rng.chance(style.onset_stroke_share)) continue;
    GestureStroke g;
    g.time_s = onset;
    g.amplitude = style.amplitude * (0.45 + 0.55 * loudness_at(loudness, onset));
    if (rng.chance(style.two_handed_share)) {
      g.left = g.right = true;
    } else {
      const bool preferred = rng.chance(style.preferred_hand_share);
      g.right = preferred == style.right_handed;
      g.left = !g.right;
    }
    g.shape = style.palette[rng.index(style.palette.size())];
    strokes.push_back(g);
    last = onset;
  }
  return strokes;
}

// What the strokes add to an arm's phrase hold, as of one stroke's stop.
struct ArmKey {
  double raise = 0, abduct = 0, elbow = 0, wrist = 0;
  std::array<double, kFingerCount> curl = shape_curl(HandShape::kRelaxed);
};

struct StrokeKey {
  double time_s = 0;
  ArmKey left, right;
  double head_pitch = 0;
};

// One key per stroke. A stroking arm swings to its next extreme, alternately
// up (lifted, the elbow bent) and down, by the stroke's amplitude, with the
// stroke's offset and hand shape; the other arm settles back halfway towards
// its hold. Every body part is keyed on every stroke so that all of them stop
// together on the onset.
std::vector<StrokeKey> stroke_keys(const std::vector<GestureStroke>& strokes, const GestureStyle& style,
                                   const std::vector<double>& loudness, SyntheticRng& rng) {
  std::vector<StrokeKey> keys;
  ArmKey arms[2];
  bool up[2] = {true, true};
  bool nod_down = true;
  double last_time = -1e9;
  for (const GestureStroke& s : strokes) {
    const double abduct = rng.uniform(-0.5, 1.0) * style.lateral_spread;
    const double raise = rng.uniform(-0.15, 0.25);
    for (int side = 0; side < 2; ++side) {
      ArmKey& a = arms[side];
      if (!(side == 0 ? s.left : s.right)) {
        a.raise *= 0.5;
        a.abduct *= 0.5;
        a.elbow *= 0.5;
        a.wrist *= 0.5;
        continue;
      }
      // Quick successions of strokes swing less far.
      const double reach = std::min(1.0, (s.time_s - last_time) / kFullSwingInterval);
      const double lift = (up[side] ? 1.0 : 0.15) * reach * s.amplitude;
      up[side] = !up[side];
      a.raise = raise + 0.6 * lift;
      a.abduct = abduct;
      a.elbow = 0.9 * lift;
      a.wrist = 0.25 * lift;
      a.curl = shape_curl(s.shape);
    }
    StrokeKey k;
    k.time_s = s.time_s - kStopLead;
    k.left = arms[0];
    k.right = arms[1];
    k.head_pitch = nod_down ? style.nod_amount * (0.4 + 0.6 * loudness_at(loudness, s.time_s)) : 0.0;
    nod_down = !nod_down;
    keys.push_back(k);
    last_time = s.time_s;
  }
  return keys;
}

ArmKey blend(const ArmKey& a, const ArmKey& b, double w) {
  ArmKey out;
  out.raise = a.raise + w * (b.raise - a.raise);
  out.abduct = a.abduct + w * (b.abduct - a.abduct);
  out.elbow = a.elbow + w * (b.elbow - a.elbow);
  out.wrist = a.wrist + w * (b.wrist - a.wrist);
  for (int i = 0; i < kFingerCount; ++i) out.curl[i] = a.curl[i] + w * (b.curl[i] - a.curl[i]);
  return out;
}

// The keys at time t: held before the first and after the last, minimum-jerk
// between neighbours.
StrokeKey key_at(const std::vector<StrokeKey>& keys, double t) {
  if (keys.empty()) return StrokeKey{};
  const auto next = std::upper_bound(keys.begin(), keys.end(), t,
                                     [](double v, const StrokeKey& k) { return v < k.time_s; });
  if (next == keys.begin()) return keys.front();
  if (next == keys.end()) return keys.back();
  const StrokeKey& a = *(next - 1);
  const StrokeKey& b = *next;
  const double w = minimum_jerk((t - a.time_s) / (b.time_s - a.time_s));
  StrokeKey k;
  k.time_s = t;
  k.left = blend(a.left, b.left, w);
  k.right = blend(a.right, b.right, w);
  k.head_pitch = a.head_pitch + w * (b.head_pitch - a.head_pitch);
  return k;
}

// An arm: the phrase hold (scaled by how far into gesture space the body is)
// plus what the strokes add.
ArmPose arm_pose(const ArmKey& key, double hold, double active, double breathe) {
  ArmPose arm;
  arm.raise = hold * 0.5 + active * key.raise + breathe;
  arm.abduct = hold * 0.1 + active * key.abduct;
  arm.elbow = hold * 0.4 + active * key.elbow;
  arm.wrist = active * key.wrist - 0.1 * hold;
  const std::array<double, kFingerCount> relaxed = shape_curl(HandShape::kRelaxed);
  for (int i = 0; i < kFingerCount; ++i) arm.curl[i] = relaxed[i] + active * (key.curl[i] - relaxed[i]);
  return arm;
}

}  // namespace

// Clip-long windows every two frames, their onsets merged when within 20 ms.
std::vector<double> clip_level_onsets(const Waveform& audio) {
  const auto settings = audio::librosa_onset_settings(audio::LibrosaOnsetVersion::kV0_10, audio.sample_rate);
  const int64_t window = std::min<int64_t>(audio.size(), kTrainingClipSamples);
  const int64_t hop = 2 * kSpeechSampleRate / kMotionFps;
  std::vector<double> all;
  for (int64_t start = 0;; start += hop) {
    const int64_t begin = std::min(start, audio.size() - window);
    for (double t : audio::onset_times(audio.samples.data() + begin, window, settings))
      all.push_back(t + static_cast<double>(begin) / audio.sample_rate);
    if (begin + window >= audio.size()) break;
  }
  std::sort(all.begin(), all.end());
  std::vector<double> merged;
  for (double t : all)
    if (merged.empty() || t - merged.back() > 0.02) merged.push_back(t);
  return merged;
}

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
  std::vector<SpeechPause> rests;
  for (const SpeechPause& p : speech.pauses)
    if (p.end_s - p.start_s >= kRestPauseSeconds) rests.push_back(p);
  const std::vector<double> onsets = clip_level_onsets(speech.waveform);
  GestureTrack track;
  track.strokes = plan_strokes(onsets, rests, duration, speaker.style, loudness, rng);
  const std::vector<StrokeKey> keys = stroke_keys(track.strokes, speaker.style, loudness, rng);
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
    const StrokeKey key = key_at(keys, t);
    pose.head_pitch = active * key.head_pitch;
    // The free arm stays lower than the gesturing one.
    pose.left = arm_pose(key.left, active * (right_preferred ? 0.5 : 1.0), active, breathe);
    pose.right = arm_pose(key.right, active * (right_preferred ? 1.0 : 0.5), active, breathe);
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
