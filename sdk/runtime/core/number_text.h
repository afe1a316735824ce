// Numbers as messages show them: six significant digits ("1e+39", "inf",
// "nan"), and times to the millisecond.
#pragma once

#include <cstdio>
#include <string>

namespace c2g2 {

inline std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A time in messages: "1.234 s".
inline std::string seconds_text(double seconds) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f s", seconds);
  return text;
}

}  // namespace c2g2
