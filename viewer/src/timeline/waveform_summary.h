// WaveformSummary: min/max of mono speech samples in a pyramid of buckets
// (16 samples at level 0, doubling at each level up to one bucket), so the
// waveform lane costs O(1) per pixel column at any zoom.
#pragma once

#include <cstdint>
#include <vector>

namespace c2g2::viewer {

struct SampleRange {
  float min = 0.0f;
  float max = 0.0f;
};

class WaveformSummary {
 public:
  static constexpr int64_t kBaseBucketSamples = 16;

  WaveformSummary() = default;  // no audio
  // Copies `samples`; throws std::runtime_error naming the first non-finite
  // sample, or when sample_rate is not 1 .. 1,000,000.
  WaveformSummary(std::vector<float> samples, int sample_rate);

  bool empty() const { return samples_.empty(); }
  int64_t sample_count() const { return static_cast<int64_t>(samples_.size()); }
  int sample_rate() const { return sample_rate_; }
  double duration_seconds() const;

  int level_count() const { return static_cast<int>(levels_.size()); }
  static int64_t bucket_samples(int level) { return kBaseBucketSamples << level; }
  int64_t bucket_count(int level) const { return static_cast<int64_t>(levels_.at(level).size()); }
  // Min/max of the samples [index * bucket_samples(level), ...) (the last
  // bucket of a level may be partial).
  SampleRange bucket(int level, int64_t index) const { return levels_.at(level).at(index); }

  // Exact min/max of samples [begin, end) after clipping it to the samples;
  // {0, 0} when nothing is left. O(log n).
  SampleRange exact_range(int64_t begin, int64_t end) const;

  // The coarsest level whose buckets are no longer than `span` samples, or -1
  // (raw samples) when span is shorter than a level-0 bucket.
  int level_for_span(int64_t span) const;
  // What the waveform lane draws for one column covering [begin, end): the
  // min/max of the buckets of level_for_span(end - begin) that overlap the
  // range (raw samples at level -1), clipped to the samples. It contains the
  // exact range and costs O(1).
  SampleRange column_range(int64_t begin, int64_t end) const;

 private:
  SampleRange raw_range(int64_t begin, int64_t end) const;

  std::vector<float> samples_;
  int sample_rate_ = 0;
  std::vector<std::vector<SampleRange>> levels_;
};

}  // namespace c2g2::viewer
