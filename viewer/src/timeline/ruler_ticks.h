// Ruler ticks for the frame ruler: a major step (labelled with its frame
// number, and with the time where it falls on a whole second) and a minor
// step, both chosen from steps that line up with seconds at the model's frame
// rate, the finest that keeps labels apart at the current zoom.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "timeline/timeline_view.h"

namespace c2g2::viewer {

struct RulerSpacing {
  int64_t major_frames = 1;
  int64_t minor_frames = 1;  // divides major_frames; equal to it when no minor ticks fit
};

struct RulerTick {
  int64_t frame = 0;
  bool major = false;
  bool whole_second = false;  // frame is a whole number of seconds (gets a time label)
};

// The candidate steps in frames, ascending: the divisors of the frame rate
// below one second (1, 3, 5 at 15 fps) when it is a whole number (else 1, 2,
// 5, 10, ... below one second), then 1, 2, 5, 10, 15, 30 s, 1, 2, 5, 10, 15,
// 30 min and 1 h. Throws when fps is not positive and finite.
std::vector<int64_t> ruler_step_candidates(double fps);

// The smallest candidate step at least `min_major_pixels` wide (the largest
// when none is), and the smallest candidate dividing it that is at least
// `min_minor_pixels` wide.
RulerSpacing choose_ruler_spacing(double pixels_per_frame, double fps, double min_major_pixels = 64.0,
                                  double min_minor_pixels = 8.0);

// The ticks inside the view (frames 0 .. frame_count), ascending.
std::vector<RulerTick> visible_ruler_ticks(const TimelineView& view, const RulerSpacing& spacing, double fps);

// A time label: "7s" below a minute, "1:05" up to an hour, "1:02:05" beyond.
std::string format_ruler_seconds(int64_t seconds);

}  // namespace c2g2::viewer
