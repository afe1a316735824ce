#include "timeline/onset_markers.h"

#include <c2g2/c2g2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace c2g2::viewer {

std::vector<double> detect_onset_seconds(const std::vector<float>& samples, int sample_rate) {
  const auto count = static_cast<int64_t>(samples.size());
  size_t written = 0;
  // Query the count, then fill (the SDK's array protocol).
  c2g2_status status = c2g2_detect_onsets(samples.data(), count, sample_rate, nullptr, 0, &written);
  if (status != C2G2_OK) throw std::runtime_error(std::string("onset detection: ") + c2g2_last_error_message());
  std::vector<double> onsets(written);
  status = c2g2_detect_onsets(samples.data(), count, sample_rate, onsets.data(), onsets.size(), &written);
  if (status != C2G2_OK) throw std::runtime_error(std::string("onset detection: ") + c2g2_last_error_message());
  onsets.resize(std::min(written, onsets.size()));
  return onsets;
}

std::vector<int64_t> onset_frames(const std::vector<double>& onset_seconds, double fps, int64_t frame_count) {
  if (!std::isfinite(fps) || fps <= 0.0) throw std::runtime_error("onset markers: fps must be positive and finite");
  std::vector<int64_t> frames;
  for (size_t i = 0; i < onset_seconds.size(); ++i) {
    const double seconds = onset_seconds[i];
    if (!std::isfinite(seconds)) {
      throw std::runtime_error("onset markers: onset " + std::to_string(i) + " is not a finite time");
    }
    // A hair of tolerance so an onset exactly on a frame's start (k / fps in
    // floating point) lands on that frame rather than the one before.
    const double frame = std::floor(seconds * fps + 1e-9);
    if (frame < 0.0 || frame >= static_cast<double>(frame_count)) continue;
    frames.push_back(static_cast<int64_t>(frame));
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace c2g2::viewer
