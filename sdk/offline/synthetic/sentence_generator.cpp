#include "synthetic/sentence_generator.h"

#include <array>
#include <cctype>

namespace c2g2 {
namespace {

template <size_t N>
const char* pick(SyntheticRng& rng, const std::array<const char*, N>& words) {
  return words[rng.index(N)];
}

const std::array<const char*, 16> kSubjects = {
    "my grandmother", "the whole team", "every engineer", "a friend of mine", "the city council", "our audience",
    "most scientists", "this little company", "the first student", "my neighbour", "nobody in the room",
    "a young doctor", "the orchestra", "people like us", "the old farmer", "an entire generation"};
const std::array<const char*, 16> kVerbs = {
    "discovered", "built", "imagined", "remembered", "explained", "changed", "ignored", "celebrated",
    "questioned", "measured", "designed", "rejected", "shared", "protected", "predicted", "understood"};
const std::array<const char*, 16> kObjects = {
    "a better way to listen", "the price of water", "a tiny machine", "the oldest library in town",
    "three hundred letters", "a completely new language", "the shape of the coastline", "our biggest mistake",
    "a simple question", "the sound of the ocean", "every single number", "the map of the stars",
    "a recipe for bread", "the empty stadium", "a garden on the roof", "the story behind it"};
const std::array<const char*, 12> kTimes = {
    "last year", "in nineteen ninety", "every morning", "after the storm", "two weeks later", "before anyone noticed",
    "in the middle of the night", "during the war", "on a Tuesday", "when I was seven", "for a decade", "right away"};
const std::array<const char*, 12> kAdjectives = {
    "amazing", "terrible", "beautiful", "strange", "important", "ridiculous", "powerful", "fragile", "obvious",
    "surprising", "dangerous", "wonderful"};
const std::array<const char*, 10> kOpeners = {
    "Honestly,", "You know,", "So,", "Look,", "And then,", "Believe it or not,", "Actually,", "Well,",
    "Here is the thing:", "Of course,"};
const std::array<const char*, 8> kQuestions = {
    "Why would anyone do that", "What happens next", "How do we fix it", "Who decides what matters",
    "Can you imagine that", "Where does the money go", "Is that really true", "What would you choose"};

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

std::string generate_sentence(SyntheticRng& rng) {
  std::string s;
  switch (rng.index(5)) {
    case 0:
      s = std::string(pick(rng, kSubjects)) + " " + pick(rng, kVerbs) + " " + pick(rng, kObjects) + " " +
          pick(rng, kTimes) + ".";
      break;
    case 1:
      s = std::string(pick(rng, kOpeners)) + " " + pick(rng, kSubjects) + " " + pick(rng, kVerbs) + " " +
          pick(rng, kObjects) + ", and it was " + pick(rng, kAdjectives) + ".";
      break;
    case 2:
      s = std::string(pick(rng, kQuestions)) + "?";
      break;
    case 3:
      s = std::string("It is ") + pick(rng, kAdjectives) + " how " + pick(rng, kSubjects) + " " + pick(rng, kVerbs) +
          " " + pick(rng, kObjects) + "!";
      break;
    default:
      s = std::string(pick(rng, kTimes)) + ", " + pick(rng, kSubjects) + " " + pick(rng, kVerbs) + " " +
          pick(rng, kObjects) + ", but " + pick(rng, kSubjects) + " " + pick(rng, kVerbs) + " " + pick(rng, kObjects) +
          ".";
      break;
  }
  return capitalised(s);
}

std::string generate_passage(SyntheticRng& rng, int count) {
  std::string text;
  for (int i = 0; i < count; ++i) {
    if (i > 0) text += ' ';
    text += generate_sentence(rng);
  }
  return text;
}

}  // namespace c2g2
