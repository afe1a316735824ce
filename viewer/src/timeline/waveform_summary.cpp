#include "timeline/waveform_summary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace c2g2::viewer {

namespace {

SampleRange merge(const SampleRange& a, const SampleRange& b) {
  return {std::min(a.min, b.min), std::max(a.max, b.max)};
}

// Folds `next` into `total`, `first` telling whether total holds anything yet.
void accumulate(SampleRange& total, bool& first, const SampleRange& next) {
  total = first ? next : merge(total, next);
  first = false;
}

}  // namespace

WaveformSummary::WaveformSummary(std::vector<float> samples, int sample_rate)
    : samples_(std::move(samples)), sample_rate_(sample_rate) {
  if (sample_rate < 1 || sample_rate > 1000000) {
    throw std::runtime_error("waveform: sample rate " + std::to_string(sample_rate) + " is outside 1 .. 1000000");
  }
  for (size_t i = 0; i < samples_.size(); ++i) {
    if (!std::isfinite(samples_[i])) {
      throw std::runtime_error("waveform: sample " + std::to_string(i) + " of " + std::to_string(samples_.size()) +
                               " is not finite");
    }
  }
  if (samples_.empty()) return;

  std::vector<SampleRange> base((samples_.size() + kBaseBucketSamples - 1) / kBaseBucketSamples);
  for (size_t b = 0; b < base.size(); ++b) {
    base[b] = raw_range(static_cast<int64_t>(b) * kBaseBucketSamples, static_cast<int64_t>(b + 1) * kBaseBucketSamples);
  }
  levels_.push_back(std::move(base));
  while (levels_.back().size() > 1) {
    const std::vector<SampleRange>& below = levels_.back();
    std::vector<SampleRange> above((below.size() + 1) / 2);
    for (size_t b = 0; b < above.size(); ++b) {
      above[b] = 2 * b + 1 < below.size() ? merge(below[2 * b], below[2 * b + 1]) : below[2 * b];
    }
    levels_.push_back(std::move(above));
  }
}

double WaveformSummary::duration_seconds() const {
  return sample_rate_ > 0 ? static_cast<double>(samples_.size()) / sample_rate_ : 0.0;
}

SampleRange WaveformSummary::raw_range(int64_t begin, int64_t end) const {
  begin = std::max<int64_t>(begin, 0);
  end = std::min(end, sample_count());
  if (begin >= end) return {};
  const auto first = samples_.begin() + begin;
  const auto [low, high] = std::minmax_element(first, samples_.begin() + end);
  return {*low, *high};
}

SampleRange WaveformSummary::exact_range(int64_t begin, int64_t end) const {
  begin = std::max<int64_t>(begin, 0);
  end = std::min(end, sample_count());
  if (begin >= end) return {};

  // Whole level-0 buckets inside [begin, end); the last bucket may be partial
  // and is whole when the range runs to the last sample.
  int64_t lo = (begin + kBaseBucketSamples - 1) / kBaseBucketSamples;
  int64_t hi = end == sample_count() ? bucket_count(0) : end / kBaseBucketSamples;
  if (lo >= hi) return raw_range(begin, end);

  SampleRange total;
  bool first = true;
  if (begin < lo * kBaseBucketSamples) accumulate(total, first, raw_range(begin, lo * kBaseBucketSamples));
  if (hi * kBaseBucketSamples < end) accumulate(total, first, raw_range(hi * kBaseBucketSamples, end));
  // Bottom-up segment-tree walk: bucket j of level l + 1 covers buckets 2j
  // and 2j + 1 of level l.
  for (int level = 0; lo < hi; ++level) {
    if (lo & 1) accumulate(total, first, levels_[level][lo++]);
    if (hi & 1) accumulate(total, first, levels_[level][--hi]);
    lo /= 2;
    hi /= 2;
  }
  return total;
}

int WaveformSummary::level_for_span(int64_t span) const {
  if (span < kBaseBucketSamples || levels_.empty()) return -1;
  int level = 0;
  while (level + 1 < level_count() && bucket_samples(level + 1) <= span) ++level;
  return level;
}

SampleRange WaveformSummary::column_range(int64_t begin, int64_t end) const {
  const int level = level_for_span(end - begin);
  begin = std::max<int64_t>(begin, 0);
  end = std::min(end, sample_count());
  if (begin >= end) return {};
  if (level < 0) return raw_range(begin, end);
  const int64_t size = bucket_samples(level);
  SampleRange total;
  bool first = true;
  for (int64_t b = begin / size; b <= (end - 1) / size; ++b) accumulate(total, first, levels_[level][b]);
  return total;
}

}  // namespace c2g2::viewer
