#include "document/precision_words.h"

namespace c2g2::viewer {

const char* precision_word(Precision precision) {
  switch (precision) {
    case Precision::kDefault: return "default";
    case Precision::kFp32: return "fp32";
    case Precision::kBf16: return "bf16";
  }
  return "default";
}

std::optional<Precision> precision_of_word(const std::string& word) {
  for (const Precision precision : {Precision::kDefault, Precision::kFp32, Precision::kBf16})
    if (word == precision_word(precision)) return precision;
  return std::nullopt;
}

}  // namespace c2g2::viewer
