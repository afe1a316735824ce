// A word of a transcript with its time span in the recording, as speech
// recognisers, aligners and speech synthesis report it.
#pragma once

#include <string>

namespace c2g2 {

struct TimedWord {
  std::string word;
  double start_s = 0.0;  // seconds from the start of the recording
  double end_s = 0.0;
};

}  // namespace c2g2
