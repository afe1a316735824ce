#include "test_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "motion/skeleton.h"

namespace c2g2::test {

namespace {

void put_u32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
}
void put_u16(std::string& s, uint16_t v) {
  s.push_back(char(v & 0xff));
  s.push_back(char(v >> 8));
}

// A mono WAV file's header: `format` 1 (PCM) or 3 (IEEE float).
std::string wav_header(uint16_t format, uint16_t bytes_per_sample, int sample_rate, size_t samples) {
  const uint32_t data_bytes = uint32_t(samples * bytes_per_sample);
  std::string w = "RIFF";
  put_u32(w, 36 + data_bytes);
  w += "WAVEfmt ";
  put_u32(w, 16);
  put_u16(w, format);
  put_u16(w, 1);  // mono
  put_u32(w, uint32_t(sample_rate));
  put_u32(w, uint32_t(sample_rate) * bytes_per_sample);
  put_u16(w, bytes_per_sample);
  put_u16(w, uint16_t(8 * bytes_per_sample));
  w += "data";
  put_u32(w, data_bytes);
  return w;
}

}  // namespace

std::string wav_pcm16_bytes(const std::vector<float>& samples, int sample_rate) {
  std::string w = wav_header(1, 2, sample_rate, samples.size());
  for (float v : samples) put_u16(w, uint16_t(int16_t(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f))));
  return w;
}

std::string wav_float32_bytes(const std::vector<float>& samples, int sample_rate) {
  std::string w = wav_header(3, 4, sample_rate, samples.size());
  for (float v : samples) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put_u32(w, bits);
  }
  return w;
}

std::vector<float> speaker_reference_frame(double scale) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedExpressive);
  std::vector<float> frame(spec.mean_dir_vec.size());
  for (size_t b = 0; b < spec.bones.size(); ++b) {
    const float* m = spec.mean_dir_vec.data() + 3 * b;
    const double norm = std::sqrt(double(m[0]) * m[0] + double(m[1]) * m[1] + double(m[2]) * m[2]);
    for (size_t k = 0; k < 3; ++k) frame[3 * b + k] = float(m[k] / norm * spec.bones[b].length * scale);
  }
  return frame;
}

}  // namespace c2g2::test
