// Writes a synthetic take as a folder other tools can read:
//   audio.wav         16 kHz mono, 16-bit PCM
//   motion_real.json  real-length motion (docs/formats/motion.md)
//   motion_unit.json  unit-vector motion
//   take.json         text, speaker, words, syllable onsets, pauses, strokes
// Every file is written atomically; the folder is created if missing.
#pragma once

#include <string>

#include "audio/waveform.h"
#include "synthetic/corpus_generator.h"

namespace c2g2 {

// 16-bit PCM WAV bytes (samples clipped to [-1, 1]).
std::string encode_wav_pcm16(const Waveform& audio);

// The annotations of take.json.
std::string encode_take_json(const SyntheticTake& take);

void write_take_folder(const std::string& folder, const SyntheticTake& take);

}  // namespace c2g2
