#include "audio/waveform.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/limits.h"
#include "core/number_text.h"

namespace c2g2 {

void check_samples(const float* samples, int64_t count, int sample_rate, const std::string& label) {
  for (int64_t i = 0; i < count; ++i) {
    const float v = samples[i];
    if (std::fabs(v) <= kMaxSpeechSample) continue;
    const std::string what = std::isnan(v)   ? "NaN"
                             : std::isinf(v) ? "infinite"
                                             : short_number(v) + ", beyond the limit of ±" + short_number(kMaxSpeechSample);
    char at[48];
    std::snprintf(at, sizeof at, " (at %.3f s)", static_cast<double>(i) / sample_rate);
    fail(ErrorCode::kInvalidArgument, label + ": sample " + std::to_string(i) + at + " is " + what);
  }
}

}  // namespace c2g2
