// Speech onsets as timeline markers: detection through the SDK's public
// c2g2_detect_onsets (seconds), and the conversion to frame markers.
#pragma once

#include <cstdint>
#include <vector>

namespace c2g2::viewer {

// Onset times in seconds, ascending; throws std::runtime_error with the SDK's
// message when detection fails (sample rate outside 8000 .. 192000, ...).
std::vector<double> detect_onset_seconds(const std::vector<float>& samples, int sample_rate);

// The frame whose cell holds each onset (floor(t * fps)), ascending, without
// repeats, leaving out those outside [0, frame_count). Throws on a
// non-finite time or a frame rate that is not positive and finite.
std::vector<int64_t> onset_frames(const std::vector<double>& onset_seconds, double fps, int64_t frame_count);

}  // namespace c2g2::viewer
