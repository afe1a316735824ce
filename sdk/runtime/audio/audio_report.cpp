#include "audio/audio_report.h"

#include <cmath>
#include <cstdio>

#include "core/number_text.h"

namespace c2g2 {
namespace {

std::string decibels(double amplitude) {
  if (amplitude <= 0) return "-inf dBFS";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f dBFS", 20.0 * std::log10(amplitude));
  return text;
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f%%", 100.0 * fraction);
  return text;
}

}  // namespace

std::vector<std::string> audio_warnings(const AudioReport& report) {
  std::vector<std::string> lines;
  if (report.is_silent)
    lines.push_back(report.source + ": the audio is silent (RMS " + decibels(report.rms) +
                    "); the generated motion will be rest-like");
  if (report.out_of_range_samples > 0)
    lines.push_back(report.source + ": " + std::to_string(report.out_of_range_samples) +
                    " samples lie beyond full scale [-1, 1] (largest magnitude " +
                    short_number(report.out_of_range_peak) + ") and were clipped to it");
  if (report.clipped_fraction >= kClipWarningFraction)
    lines.push_back(report.source + ": " + percent(report.clipped_fraction) +
                    " of the samples are clipped (the recording is distorted)");
  return lines;
}

}  // namespace c2g2
