// Speech for the synthetic corpus: libespeak-ng run in-process, with the word
// and phoneme events it reports turned into word timings and syllable onsets.
//
// espeak-ng keeps one global synthesiser and is not thread-safe, so every call
// here holds one process-wide mutex: synthesis from several threads is safe
// but runs one sentence at a time. Nothing else in the process may call
// espeak-ng directly.
#pragma once

#include <string>
#include <vector>

#include "audio/timed_word.h"
#include "audio/waveform.h"

namespace c2g2 {

struct SynthVoice {
  std::string name = "en-us";  // an espeak-ng voice ("en-us", "en", "en-gb-scotland", ...)
  std::string variant;         // "m3", "f2", ... (espeak-ng-data/voices/!v); empty: none
  int rate_wpm = 165;          // espeakRATE, 80–450 words per minute
  int pitch = 50;              // espeakPITCH, 0–100
  int pitch_range = 50;        // espeakRANGE, 0 monotone – 100
};

// A vowel onset: the start of the vowel that forms a syllable's nucleus (a
// run of vowel phonemes counts once, so diphthongs split by espeak-ng do not
// make two syllables).
struct SyllableOnset {
  double time_s = 0.0;
  int word = 0;           // index into SynthesizedSpeech::words
  bool stressed = false;  // carries the word's primary stress
};

// A silence between words (a pause phoneme or a clause end) of at least
// kMinPauseSeconds.
struct SpeechPause {
  double start_s = 0.0;
  double end_s = 0.0;
};
constexpr double kMinPauseSeconds = 0.15;

struct SynthesizedSpeech {
  std::string text;
  Waveform waveform;  // 16 kHz mono
  std::vector<TimedWord> words;
  std::vector<SyllableOnset> syllables;
  std::vector<SpeechPause> pauses;
};

// The gaps of at least kMinPauseSeconds before, between and after `words`.
std::vector<SpeechPause> find_pauses(const std::vector<TimedWord>& words, double duration_s);

// Synthesises ASCII/UTF-8 text. Errors: kInvalidArgument for an empty text or
// an unknown voice or out-of-range parameter, kInternal when espeak-ng
// cannot start (e.g. espeak-ng-data missing). espeak-ng 1.51 carries state
// between utterances, so a repeat of the same call can differ by a few
// samples; a process making the same calls in the same order gets identical
// output.
SynthesizedSpeech synthesize_speech(const std::string& text, const SynthVoice& voice);

}  // namespace c2g2
