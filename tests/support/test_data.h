// Inputs the tests make themselves, so that a test needing only *a* speaker
// reference or a WAV file of its own samples does not depend on ../shared
// (speech: spoken_speech.h).
#pragma once

#include <string>
#include <vector>

namespace c2g2::test {

// `samples` (mono, clipped to [-1, 1]) as the bytes of a 16-bit PCM WAV file.
std::string wav_pcm16_bytes(const std::vector<float>& samples, int sample_rate = 16000);
// `samples` (mono, any value, NaN included) as the bytes of a 32-bit float WAV file.
std::string wav_float32_bytes(const std::vector<float>& samples, int sample_rate = 16000);

// A real-length TED Expressive speaker reference frame (126 floats): the
// mean pose's bone directions at the skeleton's bone lengths times `scale`,
// i.e. a speaker `scale` times the canonical size.
std::vector<float> speaker_reference_frame(double scale = 1.05);

}  // namespace c2g2::test
