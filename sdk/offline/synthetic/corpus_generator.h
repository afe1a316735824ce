// The synthetic co-speech corpus: takes of espeak-ng speech with procedural
// gestures (procedural_gesture.h) by invented speakers (synthetic_speaker.h).
// Everything random follows from CorpusOptions::seed (texts, speakers, pauses,
// strokes). Motion is byte-identical for identical speech; the speech itself
// is byte-identical only for the same sequence of syntheses from process start,
// because espeak-ng 1.51 keeps state between utterances (docs/synthetic_corpus.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "audio/waveform.h"
#include "motion/motion.h"
#include "synthetic/procedural_gesture.h"
#include "synthetic/speech_synth.h"
#include "synthetic/synthetic_speaker.h"

namespace c2g2 {

struct CorpusOptions {
  uint64_t seed = 1;
  int speakers = 4;           // 1–64
  int takes_per_speaker = 2;  // 1–10 000
  int min_sentences = 3;      // per take
  int max_sentences = 5;
  // Silence inserted between sentences; gaps of kRestPauseSeconds or more
  // bring the arms back to rest.
  double min_gap_s = 0.2;
  double max_gap_s = 1.2;
};

struct SyntheticTake {
  std::string name;  // "<speaker name>_take_0003"
  int speaker_id = 0;
  std::string speaker_name;
  std::string text;
  Waveform audio;  // 16 kHz mono
  Motion real;     // 15 fps, real length
  Motion unit;     // 15 fps, unit vectors
  std::vector<TimedWord> words;
  std::vector<SyllableOnset> syllables;
  std::vector<SpeechPause> pauses;
  std::vector<GestureStroke> strokes;  // ground-truth beats
};

struct SyntheticCorpus {
  std::vector<SyntheticSpeaker> speakers;
  std::vector<SyntheticTake> takes;  // speaker-major: all takes of speaker 0 first
};

// Throws kInvalidArgument for options out of range.
void validate_corpus_options(const CorpusOptions& options);

// One take; `take_index` picks its own random stream, so a take can be made
// alone with the same text, pauses and stroke choices as in generate_corpus.
SyntheticTake generate_take(const CorpusOptions& options, const SyntheticSpeaker& speaker, int take_index);

// The speakers of generate_corpus(options), for making its takes one at a time.
std::vector<SyntheticSpeaker> corpus_speakers(const CorpusOptions& options);

SyntheticCorpus generate_corpus(const CorpusOptions& options);

}  // namespace c2g2
