// Procedural upper-body and finger motion that follows synthetic speech: a
// stand-in for motion capture, not a model of real people. At 15 fps:
//   * the arms rise into gesture space for each phrase and return to the
//     rest pose (the dataset's mean pose) in pauses of kRestPauseSeconds or more;
//   * strokes land on the speech's acoustic onsets, as librosa detects them
//     (the audio side of the BC metric), as many as the speaker's tempo
//     allows: the hands travel from one stroke pose to the next and come to
//     rest exactly on each onset, swinging alternately up and down, farther
//     the louder the onset;
//   * each stroke takes a hand shape from the speaker's palette and a
//     sideways/forward offset, so no two strokes look alike;
//   * the head bobs with the strokes, deeper on loud ones; spine and head
//     drift slowly.
#pragma once

#include <cstdint>
#include <vector>

#include "motion/motion.h"
#include "synthetic/speech_synth.h"
#include "synthetic/synthetic_speaker.h"

namespace c2g2 {

constexpr double kRestPauseSeconds = 0.6;

struct GestureStroke {
  double time_s = 0.0;  // the acoustic onset it lands on
  bool left = false;    // which arms beat
  bool right = false;
  double amplitude = 0.0;
  HandShape shape = HandShape::kRelaxed;
};

struct GestureTrack {
  Motion real;  // TED Expressive, real length, the speaker's bone lengths exactly
  Motion unit;  // the same, unit vectors
  std::vector<GestureStroke> strokes;
};

// The onsets BC's detector finds in any training clip of `audio`: it
// normalises its envelope per clip, so a pass over a whole take misses the
// weaker ones. Sorted, seconds from the start.
std::vector<double> clip_level_onsets(const Waveform& audio);

// Frames: ceil(duration × 15). Deterministic in (speech, speaker, seed).
GestureTrack generate_gestures(const SynthesizedSpeech& speech, const SyntheticSpeaker& speaker, uint64_t seed);

}  // namespace c2g2
