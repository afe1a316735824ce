// Real speech made on the spot by espeak-ng (a dependency of the SDK's
// offline part), for tests that need speech but not a particular recording.
#pragma once

#include <string>

namespace c2g2::test {

// `text` spoken by espeak-ng's en-us voice, as a 16 kHz mono 16-bit WAV file
// under the test's temporary directory. Made once per text and process
// (espeak-ng output is reproducible only within one process), so every
// caller of one process reads the same file.
std::string spoken_wav(const std::string& text);

// About two seconds of speech (one short sentence).
inline const char* const kShortSentence = "Gestures follow the rhythm of speech.";
// About five seconds of speech (three windows of motion).
inline const char* const kLongerSentence =
    "Speakers move their hands with the rhythm of what they say, and a model can learn to do the same.";

}  // namespace c2g2::test
