// Speech from memory (any format libsndfile decodes) brought to 16 kHz mono.
// Input is capped at ten seconds of audio and the fastest converter, so one
// input cannot spend the run's time in resampling.
#include "audio/speech_audio.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::AudioLoadOptions options;
  options.max_duration_seconds = 10.0;
  options.quality = c2g2::ResampleQuality::kFastest;
  c2g2::fuzz::read_or_refuse([&] { c2g2::load_speech_from_memory(data, size, "fuzz.wav", options); });
  return 0;
}
