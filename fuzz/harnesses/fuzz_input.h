// What every harness shares: libFuzzer's bytes as the std::string the
// readers take, and the rule being tested: a reader refuses bad input with
// c2g2::Error (the C ABI turns it into a status code). Anything else that
// escapes (another exception, a crash, a sanitizer report) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace c2g2::fuzz {

inline std::string input_bytes(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `read`; a `Refusal` is the expected way to refuse (the viewer's
// readers throw std::runtime_error, which c2g2::Error also is).
template <class Refusal = Error, class Read>
void read_or_refuse(Read&& read) {
  try {
    read();
  } catch (const Refusal&) {
  }
}

}  // namespace c2g2::fuzz
