#include "synthetic/synthetic_speaker.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "motion/skeleton.h"
#include "synthetic/random.h"

namespace c2g2 {
namespace {

struct VoiceChoice {
  const char* name;
  const char* variant;
  bool high;  // female variants sit higher in pitch
};
constexpr std::array<VoiceChoice, 8> kVoices = {{{"en-us", "m3", false},
                                                 {"en", "f2", true},
                                                 {"en-us", "f4", true},
                                                 {"en-gb-scotland", "m1", false},
                                                 {"en-us", "m7", false},
                                                 {"en-gb-x-rp", "f5", true},
                                                 {"en-029", "m2", false},
                                                 {"en-us-nyc", "f1", true}}};

enum class BodyPart { kTorso, kArm, kHand, kHead };

// Bone groups of TED Expressive (reference spec §2.1).
BodyPart body_part(int bone) {
  if (bone <= 2) return BodyPart::kTorso;
  if (bone == 3 || bone == 4 || bone == 20 || bone == 21) return BodyPart::kArm;
  if (bone >= 37) return BodyPart::kHead;
  return BodyPart::kHand;
}

std::vector<float> speaker_bone_lengths(SyntheticRng& rng) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedExpressive);
  const double size = rng.uniform(0.88, 1.12);
  std::array<double, 4> part{};
  for (double& p : part) p = size * rng.uniform(0.93, 1.07);
  std::vector<float> lengths;
  for (int b = 0; b < spec.bone_count(); ++b) {
    const float* parent = spec.mean_pose.data() + 3 * spec.bones[b].parent;
    const float* child = spec.mean_pose.data() + 3 * spec.bones[b].child;
    const double dx = child[0] - parent[0], dy = child[1] - parent[1], dz = child[2] - parent[2];
    lengths.push_back(static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz) *
                                         part[static_cast<size_t>(body_part(b))]));
  }
  return lengths;
}

GestureStyle speaker_style(SyntheticRng& rng) {
  GestureStyle s;
  s.amplitude = rng.uniform(0.75, 1.4);
  s.right_handed = rng.chance(0.8);
  s.preferred_hand_share = rng.uniform(0.55, 0.85);
  s.two_handed_share = rng.uniform(0.05, 0.3);
  s.min_stroke_interval_s = rng.uniform(0.16, 0.24);
  s.onset_stroke_share = rng.uniform(0.9, 1.0);
  s.nod_amount = rng.uniform(0.06, 0.16);
  s.lateral_spread = rng.uniform(0.08, 0.25);
  const std::array<HandShape, 5> all = {HandShape::kRelaxed, HandShape::kOpenPalm, HandShape::kPointing,
                                        HandShape::kPrecision, HandShape::kFist};
  // Everyone relaxes; two or three more shapes make the speaker's habit.
  s.palette = {HandShape::kRelaxed};
  const size_t extra = 2 + rng.index(2);
  const size_t first = rng.index(4);
  for (size_t k = 0; k < extra; ++k) s.palette.push_back(all[1 + (first + k) % 4]);
  return s;
}

}  // namespace

const char* hand_shape_name(HandShape shape) {
  switch (shape) {
    case HandShape::kRelaxed: return "relaxed";
    case HandShape::kOpenPalm: return "open_palm";
    case HandShape::kPointing: return "pointing";
    case HandShape::kPrecision: return "precision";
    case HandShape::kFist: return "fist";
  }
  return "relaxed";
}

std::vector<SyntheticSpeaker> make_synthetic_speakers(int count, uint64_t seed) {
  if (count < 1 || count > 64) fail(ErrorCode::kInvalidArgument, "make_synthetic_speakers: count must be 1–64");
  SyntheticRng rng(seed);
  std::vector<SyntheticSpeaker> speakers;
  for (int i = 0; i < count; ++i) {
    SyntheticRng own = rng.fork(static_cast<uint64_t>(i));
    SyntheticSpeaker s;
    s.id = i;
    s.name = std::string("synthetic_speaker_") + (i < 10 ? "0" : "") + std::to_string(i);
    const VoiceChoice& v = kVoices[static_cast<size_t>(i) % kVoices.size()];
    s.voice.name = v.name;
    s.voice.variant = v.variant;
    s.voice.rate_wpm = static_cast<int>(std::lround(own.uniform(145, 190)));
    s.voice.pitch = static_cast<int>(std::lround(own.uniform(v.high ? 50 : 30, v.high ? 70 : 50)));
    s.voice.pitch_range = static_cast<int>(std::lround(own.uniform(35, 75)));
    s.bone_lengths = speaker_bone_lengths(own);
    s.style = speaker_style(own);
    speakers.push_back(std::move(s));
  }
  return speakers;
}

}  // namespace c2g2
