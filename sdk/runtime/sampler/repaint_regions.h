// Which frames of a take a run regenerates, and which 34-frame windows that
// makes it sample again: the pin regions (frames around each keyframe pin),
// the interval of an in-between, and the windows touching either.
// Torch-free.
#pragma once

#include <cstdint>
#include <vector>

#include "sampler/generation_options.h"

namespace c2g2::sampler {

// Frames a pin regenerates: [frame − radius, frame + radius] within the take,
// the pinned frames themselves excluded (they are known).
std::vector<bool> pin_regions(const std::vector<KeyframePin>& pins, int64_t radius, int64_t frames);

// Frames [begin, end) of the take, the pinned frames excluded.
std::vector<bool> interval_region(int64_t begin, int64_t end, const std::vector<KeyframePin>& pins, int64_t frames);

// The pins inside [begin, end) (an in-between keeps the frames outside it).
std::vector<KeyframePin> pins_within(const std::vector<KeyframePin>& pins, int64_t begin, int64_t end);

// How much of the decoder's miss at a pin moves a frame `distance` frames
// from it: ½(1 + cos(π·distance/(radius + 1))), 1 at the pin, 0 beyond the radius.
double pin_weight(int64_t distance, int64_t radius);

// The windows (of `windows`) containing at least one regenerated frame, ascending.
std::vector<int64_t> windows_to_repaint(const std::vector<bool>& regenerate, int64_t windows);

}  // namespace c2g2::sampler
