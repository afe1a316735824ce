#include "test_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "motion/skeleton.h"

namespace c2g2::test {

std::string wav_pcm16_bytes(const std::vector<float>& samples, int sample_rate) {
  auto u32 = [](std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(char((v >> (8 * i)) & 0xff));
  };
  auto u16 = [](std::string& s, uint16_t v) {
    s.push_back(char(v & 0xff));
    s.push_back(char(v >> 8));
  };
  const uint32_t data_bytes = uint32_t(samples.size() * 2);
  std::string w = "RIFF";
  u32(w, 36 + data_bytes);
  w += "WAVEfmt ";
  u32(w, 16);
  u16(w, 1);  // PCM
  u16(w, 1);  // mono
  u32(w, uint32_t(sample_rate));
  u32(w, uint32_t(sample_rate) * 2);
  u16(w, 2);
  u16(w, 16);
  w += "data";
  u32(w, data_bytes);
  for (float v : samples) u16(w, uint16_t(int16_t(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f))));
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
