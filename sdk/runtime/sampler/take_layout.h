// How a long take is tiled by 34-frame windows (official long mode): windows
// start every 30 frames, window i > 0 is seeded by the previous window's last
// 4 raw frames, and those 4 overlapping frames are cross-faded. The window
// counts and the take length come from audio/audio_windows.h.
#pragma once

#include <cstdint>

#include "audio/audio_windows.h"

namespace c2g2::sampler {

constexpr int64_t kOverlapFrames = kSeedFrames;
constexpr int64_t kStrideFrames = kWindowFrames - kOverlapFrames;

constexpr int64_t window_first_frame(int64_t window) { return window * kStrideFrames; }
// Inverse of take_frame_count(); throws when `frames` is not a take length.
int64_t windows_for_frames(int64_t frames);
// Weight of the new window's frame j (0..3) in the cross-fade: (j + 1)/5;
// the previous window's dropped frame gets (4 − j)/5.
constexpr float crossfade_new_weight(int64_t j) { return static_cast<float>(j + 1) / 5.0f; }
constexpr float crossfade_previous_weight(int64_t j) { return static_cast<float>(kOverlapFrames - j) / 5.0f; }

// The window whose output a frame is taken from after blending: frames of an
// overlap belong to the later window.
int64_t owning_window(int64_t frame, int64_t windows);

}  // namespace c2g2::sampler
