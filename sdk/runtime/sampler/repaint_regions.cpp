#include "sampler/repaint_regions.h"

#include <algorithm>
#include <cmath>

#include "sampler/take_layout.h"

namespace c2g2::sampler {

std::vector<bool> pin_regions(const std::vector<KeyframePin>& pins, int64_t radius, int64_t frames) {
  std::vector<bool> regenerate(static_cast<size_t>(frames), false);
  for (const KeyframePin& pin : pins)
    for (int64_t f = std::max<int64_t>(0, pin.frame - radius); f <= std::min(frames - 1, pin.frame + radius); ++f)
      regenerate[static_cast<size_t>(f)] = true;
  for (const KeyframePin& pin : pins) regenerate[static_cast<size_t>(pin.frame)] = false;
  return regenerate;
}

std::vector<bool> interval_region(int64_t begin, int64_t end, const std::vector<KeyframePin>& pins, int64_t frames) {
  std::vector<bool> regenerate(static_cast<size_t>(frames), false);
  for (int64_t f = std::max<int64_t>(0, begin); f < std::min(end, frames); ++f) regenerate[static_cast<size_t>(f)] = true;
  for (const KeyframePin& pin : pins)
    if (pin.frame >= 0 && pin.frame < frames) regenerate[static_cast<size_t>(pin.frame)] = false;
  return regenerate;
}

std::vector<KeyframePin> pins_within(const std::vector<KeyframePin>& pins, int64_t begin, int64_t end) {
  std::vector<KeyframePin> out;
  for (const KeyframePin& pin : pins)
    if (pin.frame >= begin && pin.frame < end) out.push_back(pin);
  return out;
}

std::vector<int64_t> windows_to_repaint(const std::vector<bool>& regenerate, int64_t windows) {
  std::vector<int64_t> touched;
  const int64_t frames = static_cast<int64_t>(regenerate.size());
  for (int64_t w = 0; w < windows; ++w) {
    const int64_t first = window_first_frame(w);
    for (int64_t f = first; f < std::min(frames, first + kWindowFrames); ++f)
      if (regenerate[static_cast<size_t>(f)]) {
        touched.push_back(w);
        break;
      }
  }
  return touched;
}

double pin_weight(int64_t distance, int64_t radius) {
  if (distance < 0) distance = -distance;
  if (distance > radius) return 0.0;
  constexpr double kPi = 3.14159265358979323846;
  return 0.5 * (1.0 + std::cos(kPi * static_cast<double>(distance) / static_cast<double>(radius + 1)));
}

}  // namespace c2g2::sampler
