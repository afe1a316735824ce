#include "synthetic/speech_synth.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include "audio/speech_audio.h"
#include "core/error.h"

namespace c2g2 {
namespace {

std::mutex& espeak_mutex() {
  static std::mutex m;
  return m;
}

struct Event {
  espeak_EVENT_TYPE type;
  int text_position;  // 1-based byte offset of the word in the text
  int length;         // word length in bytes (word events)
  int sample;         // position in the synthesiser's output
  std::string phoneme;  // IPA, empty for a pause
};

struct Capture {
  std::vector<short> pcm;
  std::vector<Event> events;
};

int collect(short* wav, int count, espeak_EVENT* ev) {
  auto* capture = static_cast<Capture*>(ev->user_data);
  if (wav && count > 0) capture->pcm.insert(capture->pcm.end(), wav, wav + count);
  for (; ev->type != espeakEVENT_LIST_TERMINATED; ++ev) {
    Event e{ev->type, ev->text_position, ev->length, ev->sample, {}};
    if (ev->type == espeakEVENT_PHONEME)
      e.phoneme.assign(ev->id.string, strnlen(ev->id.string, sizeof(ev->id.string)));
    capture->events.push_back(std::move(e));
  }
  return 0;  // continue
}

// Initialised once; espeak-ng cannot be re-initialised cheaply. The output
// rate is 22 050 Hz for every voice.
int espeak_rate_locked() {
  static int rate = 0;
  if (rate == 0) {
    rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                             espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA);
    if (rate <= 0) {
      rate = 0;
      fail(ErrorCode::kInternal, "espeak-ng: cannot initialise (is espeak-ng-data installed?)");
    }
    espeak_SetSynthCallback(collect);
  }
  return rate;
}

// Reads one UTF-8 code point at `i`, advancing it.
char32_t next_code_point(const std::string& s, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
  char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
  ++i;
  for (; extra > 0 && i < s.size(); --extra, ++i) cp = (cp << 6) | (byte(i) & 0x3F);
  return cp;
}

bool is_ipa_vowel(char32_t c) {
  static constexpr char32_t kVowels[] = {U'a', U'e', U'i', U'o', U'u', U'y', U'æ', U'ø', U'œ', U'ɐ', U'ɑ',
                                         U'ɒ', U'ɔ', U'ə', U'ɚ', U'ɛ', U'ɜ', U'ɝ', U'ɞ', U'ɘ', U'ɤ', U'ɨ',
                                         U'ɪ', U'ɯ', U'ɵ', U'ɶ', U'ʉ', U'ʊ', U'ʌ', U'ʏ', U'ᵻ', U'ᵿ'};
  for (char32_t v : kVowels)
    if (c == v) return true;
  return false;
}

bool phoneme_is_vowel(const std::string& ipa) {
  size_t i = 0;
  return !ipa.empty() && is_ipa_vowel(next_code_point(ipa, i));
}

// Which syllable (vowel run) of a word carries the primary stress mark 'ˈ'
// in espeak-ng's dictionary transcription; -1 when none does (function words).
int stressed_syllable_locked(const std::string& word) {
  const void* ptr = word.c_str();
  const char* ipa = espeak_TextToPhonemes(&ptr, espeakCHARS_UTF8, espeakPHONEMES_IPA);
  if (!ipa) return -1;
  const std::string s(ipa);
  int syllables = 0;
  int stressed = -1;
  bool in_vowel = false;
  for (size_t i = 0; i < s.size();) {
    const char32_t c = next_code_point(s, i);
    if (c == U'ˈ') {
      if (stressed < 0) stressed = syllables;
      in_vowel = false;
    } else if (is_ipa_vowel(c)) {
      if (!in_vowel) ++syllables;
      in_vowel = true;
    } else if (c != U'ː') {
      in_vowel = false;
    }
  }
  return stressed;
}

void check_voice(const SynthVoice& voice) {
  const auto in = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!in(voice.rate_wpm, espeakRATE_MINIMUM, espeakRATE_MAXIMUM) || !in(voice.pitch, 0, 100) ||
      !in(voice.pitch_range, 0, 100))
    fail(ErrorCode::kInvalidArgument, "synthesize_speech: rate must be 80–450 wpm, pitch and range 0–100");
}

void configure_voice_locked(const SynthVoice& voice) {
  const std::string full = voice.variant.empty() ? voice.name : voice.name + "+" + voice.variant;
  if (espeak_SetVoiceByName(full.c_str()) != EE_OK)
    fail(ErrorCode::kInvalidArgument, "synthesize_speech: espeak-ng has no voice '" + full + "'");
  // Every parameter is set on every call: espeak-ng keeps them between calls.
  espeak_SetParameter(espeakRATE, voice.rate_wpm, 0);
  espeak_SetParameter(espeakPITCH, voice.pitch, 0);
  espeak_SetParameter(espeakRANGE, voice.pitch_range, 0);
  espeak_SetParameter(espeakVOLUME, 100, 0);
  espeak_SetParameter(espeakWORDGAP, 0, 0);
  espeak_SetParameter(espeakPUNCTUATION, espeakPUNCT_NONE, 0);
}

// Words, syllable onsets and pauses from the event stream (times in the
// synthesiser's samples, converted with `rate`).
void read_timing_locked(const std::string& text, const std::vector<Event>& events, int rate, double duration_s,
                        SynthesizedSpeech& out) {
  const auto seconds = [rate](int sample) { return static_cast<double>(sample) / rate; };
  bool word_open = false;
  int syllable_in_word = 0;
  int stressed = -1;
  bool previous_vowel = false;
  for (const Event& e : events) {
    if (word_open && (e.type == espeakEVENT_WORD || e.type == espeakEVENT_PHONEME || e.type == espeakEVENT_END))
      out.words.back().end_s = seconds(e.sample);  // the first event after its last phoneme ends it
    const bool pause = e.type == espeakEVENT_END || (e.type == espeakEVENT_PHONEME && e.phoneme.empty());
    if (pause) {
      word_open = false;
      previous_vowel = false;
    } else if (e.type == espeakEVENT_WORD) {
      const size_t start = static_cast<size_t>(std::max(e.text_position - 1, 0));
      TimedWord w;
      w.word = text.substr(std::min(start, text.size()), static_cast<size_t>(std::max(e.length, 0)));
      w.start_s = w.end_s = seconds(e.sample);
      out.words.push_back(std::move(w));
      word_open = true;
      syllable_in_word = 0;
      previous_vowel = false;
      stressed = stressed_syllable_locked(out.words.back().word);
    } else if (e.type == espeakEVENT_PHONEME && word_open) {
      const bool vowel = phoneme_is_vowel(e.phoneme);
      if (vowel && !previous_vowel) {
        out.syllables.push_back({seconds(e.sample), static_cast<int>(out.words.size()) - 1,
                                 syllable_in_word == stressed});
        ++syllable_in_word;
      }
      previous_vowel = vowel;
    }
  }
  out.pauses = find_pauses(out.words, duration_s);
}

}  // namespace

std::vector<SpeechPause> find_pauses(const std::vector<TimedWord>& words, double duration_s) {
  std::vector<SpeechPause> pauses;
  double last_end = 0.0;
  for (const TimedWord& w : words) {
    if (w.start_s - last_end >= kMinPauseSeconds) pauses.push_back({last_end, w.start_s});
    last_end = std::max(last_end, w.end_s);
  }
  if (duration_s - last_end >= kMinPauseSeconds) pauses.push_back({last_end, duration_s});
  return pauses;
}

SynthesizedSpeech synthesize_speech(const std::string& text, const SynthVoice& voice) {
  if (text.empty()) fail(ErrorCode::kInvalidArgument, "synthesize_speech: empty text");
  check_voice(voice);
  SynthesizedSpeech out;
  out.text = text;
  Capture capture;
  int rate = 0;
  {
    std::lock_guard<std::mutex> lock(espeak_mutex());
    rate = espeak_rate_locked();
    configure_voice_locked(voice);
    const espeak_ERROR status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                             espeakCHARS_UTF8, nullptr, &capture);
    if (status != EE_OK || espeak_Synchronize() != EE_OK)
      fail(ErrorCode::kInternal, "synthesize_speech: espeak-ng failed on '" + text + "'");
    read_timing_locked(text, capture.events, rate, static_cast<double>(capture.pcm.size()) / rate, out);
  }
  if (capture.pcm.empty()) fail(ErrorCode::kInternal, "synthesize_speech: espeak-ng produced no audio");
  std::vector<float> samples(capture.pcm.size());
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<float>(capture.pcm[i]) / 32768.0f;
  out.waveform = convert_to_speech(samples.data(), static_cast<int64_t>(samples.size()), 1, rate,
                                   "espeak-ng speech").waveform;
  return out;
}

}  // namespace c2g2
