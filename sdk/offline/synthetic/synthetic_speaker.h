// The invented speakers of the synthetic corpus: a voice, bone lengths and a
// gesturing style each, drawn from a seed so that a corpus can be rebuilt.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "synthetic/speech_synth.h"

namespace c2g2 {

// Hand shapes a stroke can take; a speaker uses a few of them.
enum class HandShape { kRelaxed, kOpenPalm, kPointing, kPrecision, kFist };
const char* hand_shape_name(HandShape shape);

struct GestureStyle {
  double amplitude = 1.0;            // scales every stroke (0.75 restrained – 1.4 expansive)
  bool right_handed = true;          // which arm strokes by default
  double preferred_hand_share = 0.7; // strokes made with the preferred arm alone
  double two_handed_share = 0.15;    // strokes made with both arms
  double min_stroke_interval_s = 0.3;  // tempo: no two strokes closer than this
  double onset_stroke_share = 0.95;    // acoustic onsets the tempo allows that get a stroke
  double nod_amount = 0.12;          // head bob with a stroke, radians at full loudness
  double lateral_spread = 0.15;      // how far strokes wander sideways, radians
  std::vector<HandShape> palette;    // shapes strokes draw from (never empty)
};

struct SyntheticSpeaker {
  int id = 0;
  std::string name;                // "synthetic_speaker_00", ...
  SynthVoice voice;
  std::vector<float> bone_lengths; // TED Expressive, 42 bones, real length
  GestureStyle style;
};

// `count` speakers (1–64). Bone lengths are the dataset's mean-pose lengths
// (reference spec §2.3) scaled per speaker: overall size 0.88–1.12 and the
// torso, arms, hands and head each by a further ±7 %, so no two speakers
// share a skeleton. Voices cycle through espeak-ng's English voices and
// variants with speaker-specific rate and pitch.
std::vector<SyntheticSpeaker> make_synthetic_speakers(int count, uint64_t seed);

}  // namespace c2g2
