// Varied English sentences for the synthetic corpus, from templates and word
// lists written for this project. The topics resemble talk-show speech (ideas,
// numbers, people, places) so that the rhythm, not the meaning, is realistic.
#pragma once

#include <string>

#include "synthetic/random.h"

namespace c2g2 {

// One sentence, capitalised and ending in '.', '?' or '!', 4–25 words, ASCII.
std::string generate_sentence(SyntheticRng& rng);

// `count` sentences joined by spaces; espeak-ng pauses between them.
std::string generate_passage(SyntheticRng& rng, int count);

}  // namespace c2g2
