// Shared by the viewer tests: where ../shared is (the environment's
// C2G2_ASSETS_DIR / C2G2_GOLDEN_DIR, as for the SDK's tests, else the
// build's C2G2_TEST_ASSETS_DIR / C2G2_TEST_GOLDEN_DIR), and speech the tests
// make themselves, so that a test that only needs *some* speech runs
// without ../shared. Header-only: the viewer's tests use the SDK through its
// public C ABI alone.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace c2g2::viewer::testing {

// The environment variable `name` when set, else `fallback`.
inline std::string dir_from_env(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : std::string(fallback);
}
inline std::string shared_assets_dir() { return dir_from_env("C2G2_ASSETS_DIR", C2G2_TEST_ASSETS_DIR); }
inline std::string shared_golden_dir() { return dir_from_env("C2G2_GOLDEN_DIR", C2G2_TEST_GOLDEN_DIR); }

// `seconds` of speech-like sound, 16 kHz: voiced syllables (a 120-220 Hz
// buzz with its first harmonics) of 0.15-0.25 s with sharp onsets, short
// gaps between them and a longer pause every few syllables. Deterministic.
inline std::vector<float> speech_like_samples(double seconds) {
  const int rate = 16000;
  std::vector<float> s(static_cast<size_t>(std::llround(seconds * rate)), 0.0f);
  uint32_t state = 12345;
  auto uniform = [&state] {  // a fixed LCG, so every platform makes the same sound
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24);
  };
  size_t at = size_t(0.1 * rate);
  int syllable = 0;
  while (at < s.size()) {
    const size_t length = size_t((0.15 + 0.1 * uniform()) * rate);
    const double f0 = 120.0 + 100.0 * uniform(), loudness = 0.2 + 0.2 * uniform();
    for (size_t i = 0; i < length && at + i < s.size(); ++i) {
      const double t = double(i) / rate, u = double(i) / double(length);
      const double envelope = std::min(1.0, t / 0.01) * (1.0 - u) * (1.0 - u);  // 10 ms attack, then a fall
      const double pitch = f0 * (1.0 + 0.1 * u);
      double v = 0;
      for (int h = 1; h <= 5; ++h) v += std::sin(2 * M_PI * h * pitch * t) / h;
      s[at + i] = float(loudness * envelope * v * 0.5);
    }
    at += length + size_t((++syllable % 5 == 0 ? 0.3 : 0.05 + 0.05 * uniform()) * rate);
  }
  return s;
}

// speech_like_samples(seconds) as a 16 kHz mono 16-bit PCM WAV file.
inline void write_speech_like_wav(const std::string& path, double seconds) {
  const std::vector<float> samples = speech_like_samples(seconds);
  auto u32 = [](std::string& w, uint32_t v) {
    for (int i = 0; i < 4; ++i) w.push_back(char((v >> (8 * i)) & 0xff));
  };
  auto u16 = [](std::string& w, uint16_t v) {
    w.push_back(char(v & 0xff));
    w.push_back(char(v >> 8));
  };
  const uint32_t data_bytes = uint32_t(samples.size() * 2);
  std::string w = "RIFF";
  u32(w, 36 + data_bytes);
  w += "WAVEfmt ";
  u32(w, 16);
  u16(w, 1);  // PCM
  u16(w, 1);  // mono
  u32(w, 16000);
  u32(w, 32000);
  u16(w, 2);
  u16(w, 16);
  w += "data";
  u32(w, data_bytes);
  for (float v : samples) u16(w, uint16_t(int16_t(std::lround(std::fmax(-1.0f, std::fmin(1.0f, v)) * 32767.0f))));
  std::ofstream out(path, std::ios::binary);
  out << w;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace c2g2::viewer::testing
