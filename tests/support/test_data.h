// Inputs the tests make themselves, so that a test needing only *some*
// speech or *a* speaker reference does not depend on ../shared.
#pragma once

#include <string>
#include <vector>

namespace c2g2::test {

// `seconds` of speech-like sound at 16 kHz: a gliding voiced tone whose
// loudness pulses at a syllable rate (4 Hz). Deterministic.
std::vector<float> speech_like_signal(double seconds);

// `samples` (mono, clipped to [-1, 1]) as the bytes of a 16-bit PCM WAV file.
std::string wav_pcm16_bytes(const std::vector<float>& samples, int sample_rate = 16000);
// Writes wav_pcm16_bytes() to `path` and returns `path`.
std::string write_wav_file(const std::string& path, const std::vector<float>& samples, int sample_rate = 16000);

// A real-length TED Expressive speaker reference frame (126 floats): the
// mean pose's bone directions at the skeleton's bone lengths times `scale`,
// i.e. a speaker `scale` times the canonical size.
std::vector<float> speaker_reference_frame(double scale = 1.05);

}  // namespace c2g2::test
