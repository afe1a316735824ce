#include "synthetic/corpus_generator.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "synthetic/random.h"
#include "synthetic/sentence_generator.h"

namespace c2g2 {
namespace {

// Salts that keep the random streams of the parts apart.
constexpr uint64_t kSpeakerSalt = 0x5EA4E25ull;
constexpr uint64_t kTakeSalt = 0x7A4Eull;

// Appends `part` after `gap_s` of silence, shifting its times.
void append_speech(SynthesizedSpeech& into, const SynthesizedSpeech& part, double gap_s) {
  const int64_t gap = into.waveform.samples.empty() ? 0 : std::llround(gap_s * kSpeechSampleRate);
  const double offset = static_cast<double>(into.waveform.size() + gap) / kSpeechSampleRate;
  into.waveform.samples.insert(into.waveform.samples.end(), static_cast<size_t>(gap), 0.0f);
  into.waveform.samples.insert(into.waveform.samples.end(), part.waveform.samples.begin(),
                               part.waveform.samples.end());
  const int first_word = static_cast<int>(into.words.size());
  for (TimedWord w : part.words) {
    w.start_s += offset;
    w.end_s += offset;
    into.words.push_back(std::move(w));
  }
  for (SyllableOnset s : part.syllables) {
    s.time_s += offset;
    s.word += first_word;
    into.syllables.push_back(s);
  }
  into.text += (into.text.empty() ? "" : " ") + part.text;
}

uint64_t stream_seed(uint64_t seed, uint64_t salt, uint64_t index) {
  return SyntheticRng(seed ^ salt).fork(index).next_u64();
}

}  // namespace

void validate_corpus_options(const CorpusOptions& o) {
  const bool ok = o.speakers >= 1 && o.speakers <= 64 && o.takes_per_speaker >= 1 &&
                  o.takes_per_speaker <= 10000 && o.min_sentences >= 1 && o.max_sentences >= o.min_sentences &&
                  o.max_sentences <= 50 && std::isfinite(o.min_gap_s) && std::isfinite(o.max_gap_s) &&
                  o.min_gap_s >= 0 && o.max_gap_s >= o.min_gap_s && o.max_gap_s <= 10;
  if (!ok)
    fail(ErrorCode::kInvalidArgument,
         "corpus options: need 1–64 speakers, 1–10000 takes each, 1 ≤ min_sentences ≤ max_sentences ≤ 50 "
         "and 0 ≤ min_gap_s ≤ max_gap_s ≤ 10");
}

SyntheticTake generate_take(const CorpusOptions& options, const SyntheticSpeaker& speaker, int take_index) {
  validate_corpus_options(options);
  SyntheticRng rng(stream_seed(options.seed, kTakeSalt, static_cast<uint64_t>(speaker.id) * 100003u + take_index));
  SyntheticRng text_rng = rng.fork(1);
  const int sentences =
      options.min_sentences + static_cast<int>(rng.index(size_t(options.max_sentences - options.min_sentences + 1)));
  SynthesizedSpeech speech;
  for (int i = 0; i < sentences; ++i)
    append_speech(speech, synthesize_speech(generate_sentence(text_rng), speaker.voice),
                  rng.uniform(options.min_gap_s, options.max_gap_s));
  // A little silence at the end, as a recording would have.
  speech.waveform.samples.insert(speech.waveform.samples.end(), size_t(kSpeechSampleRate / 4), 0.0f);
  speech.pauses = find_pauses(speech.words, speech.waveform.duration_seconds());

  GestureTrack gestures = generate_gestures(speech, speaker, rng.next_u64());
  SyntheticTake take;
  char index[16];
  std::snprintf(index, sizeof(index), "%04d", take_index);
  take.name = speaker.name + "_take_" + index;
  take.speaker_id = speaker.id;
  take.speaker_name = speaker.name;
  take.text = speech.text;
  take.audio = std::move(speech.waveform);
  take.real = std::move(gestures.real);
  take.unit = std::move(gestures.unit);
  for (Motion* m : {&take.real, &take.unit}) m->provenance["take"] = take.name;
  take.words = std::move(speech.words);
  take.syllables = std::move(speech.syllables);
  take.pauses = std::move(speech.pauses);
  take.strokes = std::move(gestures.strokes);
  return take;
}

std::vector<SyntheticSpeaker> corpus_speakers(const CorpusOptions& options) {
  validate_corpus_options(options);
  return make_synthetic_speakers(options.speakers, stream_seed(options.seed, kSpeakerSalt, 0));
}

SyntheticCorpus generate_corpus(const CorpusOptions& options) {
  SyntheticCorpus corpus;
  corpus.speakers = corpus_speakers(options);
  for (const SyntheticSpeaker& speaker : corpus.speakers)
    for (int t = 0; t < options.takes_per_speaker; ++t) corpus.takes.push_back(generate_take(options, speaker, t));
  return corpus;
}

}  // namespace c2g2
