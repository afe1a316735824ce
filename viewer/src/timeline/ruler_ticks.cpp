#include "timeline/ruler_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace c2g2::viewer {

namespace {

void require_fps(double fps) {
  if (!std::isfinite(fps) || fps <= 0.0) throw std::runtime_error("ruler: fps must be positive and finite");
}

bool is_whole_second(int64_t frame, double fps) {
  const double seconds = static_cast<double>(frame) / fps;
  return std::fabs(seconds - std::round(seconds)) * fps < 1e-6;
}

}  // namespace

std::vector<int64_t> ruler_step_candidates(double fps) {
  require_fps(fps);
  std::vector<int64_t> steps;
  const double rounded_fps = std::round(fps);
  if (std::fabs(fps - rounded_fps) < 1e-9) {
    const auto whole_fps = static_cast<int64_t>(rounded_fps);
    for (int64_t d = 1; d < whole_fps; ++d) {
      if (whole_fps % d == 0) steps.push_back(d);
    }
  } else {
    for (int64_t step : {1, 2, 5, 10, 20, 50, 100, 200, 500}) {
      if (static_cast<double>(step) < fps) steps.push_back(step);
    }
  }
  for (double seconds : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0}) {
    const auto step = std::max<int64_t>(1, std::llround(seconds * fps));
    if (steps.empty() || step > steps.back()) steps.push_back(step);
  }
  return steps;
}

RulerSpacing choose_ruler_spacing(double pixels_per_frame, double fps, double min_major_pixels,
                                  double min_minor_pixels) {
  const std::vector<int64_t> steps = ruler_step_candidates(fps);
  RulerSpacing spacing;
  spacing.major_frames = steps.back();
  for (int64_t step : steps) {
    if (static_cast<double>(step) * pixels_per_frame >= min_major_pixels) {
      spacing.major_frames = step;
      break;
    }
  }
  spacing.minor_frames = spacing.major_frames;
  for (int64_t step : steps) {
    if (step < spacing.major_frames && spacing.major_frames % step == 0 &&
        static_cast<double>(step) * pixels_per_frame >= min_minor_pixels) {
      spacing.minor_frames = step;
      break;
    }
  }
  return spacing;
}

std::vector<RulerTick> visible_ruler_ticks(const TimelineView& view, const RulerSpacing& spacing, double fps) {
  require_fps(fps);
  if (spacing.minor_frames <= 0 || spacing.major_frames <= 0 || spacing.major_frames % spacing.minor_frames != 0) {
    throw std::runtime_error("ruler: the minor step must be positive and divide the major step");
  }
  const double last_visible =
      std::min(view.first_frame() + view.visible_frames(), static_cast<double>(view.frame_count()));
  const auto first = static_cast<int64_t>(std::ceil(view.first_frame() / static_cast<double>(spacing.minor_frames)));
  const auto last = static_cast<int64_t>(std::floor(last_visible / static_cast<double>(spacing.minor_frames)));
  std::vector<RulerTick> ticks;
  for (int64_t i = first; i <= last; ++i) {
    RulerTick tick;
    tick.frame = i * spacing.minor_frames;
    tick.major = tick.frame % spacing.major_frames == 0;
    tick.whole_second = is_whole_second(tick.frame, fps);
    ticks.push_back(tick);
  }
  return ticks;
}

std::string format_ruler_seconds(int64_t seconds) {
  char text[32];
  const bool negative = seconds < 0;
  const int64_t s = negative ? -seconds : seconds;
  const char* sign = negative ? "-" : "";
  if (s < 60) {
    std::snprintf(text, sizeof text, "%s%llds", sign, static_cast<long long>(s));
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%s%lld:%02lld", sign, static_cast<long long>(s / 60),
                  static_cast<long long>(s % 60));
  } else {
    std::snprintf(text, sizeof text, "%s%lld:%02lld:%02lld", sign, static_cast<long long>(s / 3600),
                  static_cast<long long>(s / 60 % 60), static_cast<long long>(s % 60));
  }
  return text;
}

}  // namespace c2g2::viewer
