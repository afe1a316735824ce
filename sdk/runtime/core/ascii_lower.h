// Lower-cases ASCII letters (option words, file extensions); other bytes stay.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>

namespace c2g2 {

inline std::string ascii_lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace c2g2
