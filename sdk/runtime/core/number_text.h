// A number as messages show it: six significant digits, "1e+39", "inf", "nan".
#pragma once

#include <cstdio>
#include <string>

namespace c2g2 {

inline std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace c2g2
