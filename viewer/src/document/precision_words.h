// The words session files and viewer scripts name a precision with:
// "default", "fp32" and "bf16", as the CLI's --precision takes them (its
// parser lies behind the C ABI, which is all the viewer links).
#pragma once

#include <optional>
#include <string>

#include "document/document.h"

namespace c2g2::viewer {

// For messages refusing another word.
constexpr const char* kPrecisionWords = "'default', 'fp32' or 'bf16'";

const char* precision_word(Precision precision);
// The precision `word` names; empty for any other word (the words are lower case).
std::optional<Precision> precision_of_word(const std::string& word);

}  // namespace c2g2::viewer
