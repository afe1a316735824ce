#include "audio/speech_converter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "core/error.h"
#include "core/number_text.h"

namespace c2g2 {
namespace {

// Bounds the scratch memory whatever the channel count.
constexpr int64_t kBlockSamples = 1 << 18;

}  // namespace

int64_t speech_length(int64_t frames, int sample_rate) {
  // Split so that frames * 16000 cannot overflow.
  const int64_t whole = frames / sample_rate;
  const int64_t rest = frames % sample_rate;
  return whole * kSpeechSampleRate + (rest * kSpeechSampleRate + sample_rate - 1) / sample_rate;
}

SpeechConverter::SpeechConverter(std::string label, int sample_rate, int channels, double full_scale,
                                 int64_t declared_frames, const AudioLoadOptions& options)
    : label_(std::move(label)),
      sample_rate_(sample_rate),
      channels_(channels),
      clip_threshold_(kClipLevel * full_scale),
      max_frames_(static_cast<int64_t>(std::min(options.max_duration_seconds * sample_rate,
                                                static_cast<double>(std::numeric_limits<int64_t>::max() / 2)))) {
  if (declared_frames >= 0) {
    check_duration(declared_frames, false);
    samples_.reserve(static_cast<size_t>(speech_length(declared_frames, sample_rate)));
  }
  if (sample_rate != kSpeechSampleRate)
    resampler_.emplace(static_cast<double>(kSpeechSampleRate) / sample_rate, options.quality, label_);
}

void SpeechConverter::check_duration(int64_t frames, bool at_least) const {
  if (frames <= max_frames_) return;
  const double limit = static_cast<double>(max_frames_) / sample_rate_;
  fail(ErrorCode::kInvalidArgument, label_ + ": " + (at_least ? "more than " : "") +
                                        seconds_text(static_cast<double>(frames) / sample_rate_) +
                                        " of audio is longer than the limit of " + seconds_text(limit) +
                                        " (AudioLoadOptions::max_duration_seconds)");
}

void SpeechConverter::push(const float* interleaved, int64_t frames) {
  const int64_t block = std::max<int64_t>(1, kBlockSamples / channels_);
  for (int64_t done = 0; done < frames; done += block)
    push_block(interleaved + done * channels_, std::min(block, frames - done));
}

void mix_to_mono(const float* interleaved, int64_t frames, int channels, int sample_rate, int64_t first_frame,
                 const std::string& label, double clip_threshold, float* mono, MixCounts& counts) {
  for (int64_t f = 0; f < frames; ++f) {
    const float* frame = interleaved + f * channels;
    double sum = 0;
    for (int c = 0; c < channels; ++c) {
      const float v = frame[c];
      // A NaN would spread through the resampling filter into every window.
      if (!std::isfinite(v)) {
        const int64_t at = first_frame + f;
        fail(ErrorCode::kInvalidArgument, label + ": sample at frame " + std::to_string(at) + " (" +
                                              seconds_text(static_cast<double>(at) / sample_rate) + "), channel " +
                                              std::to_string(c + 1) + " of " + std::to_string(channels) + " is " +
                                              (std::isnan(v) ? "NaN" : "infinite"));
      }
      if (std::fabs(v) >= clip_threshold) ++counts.clipped;
      // A float source may hold any finite value; beyond full scale it is
      // clipped (and reported) before it reaches the filters and the model.
      if (std::fabs(v) > 1.0f) {
        ++counts.out_of_range;
        counts.out_of_range_peak = std::max(counts.out_of_range_peak, static_cast<double>(std::fabs(v)));
        sum += v > 0 ? 1.0 : -1.0;
        continue;
      }
      sum += v;
    }
    mono[f] = static_cast<float>(sum / channels);
  }
}

void SpeechConverter::push_block(const float* interleaved, int64_t frames) {
  check_duration(frames_ + frames, true);
  mono_.resize(static_cast<size_t>(frames));
  mix_to_mono(interleaved, frames, channels_, sample_rate_, frames_, label_, clip_threshold_, mono_.data(), counts_);
  frames_ += frames;
  if (resampler_)
    resampler_->process(mono_.data(), frames, false, samples_);
  else
    samples_.insert(samples_.end(), mono_.begin(), mono_.end());
}

SpeechAudio SpeechConverter::finish(const std::string& format) {
  if (frames_ == 0) fail(ErrorCode::kInvalidArgument, label_ + ": contains no audio (0 frames)");
  if (resampler_) resampler_->process(nullptr, 0, true, samples_);
  // libsamplerate may end a sample short or long of the exact length.
  samples_.resize(static_cast<size_t>(speech_length(frames_, sample_rate_)), 0.0f);

  SpeechAudio out;
  AudioReport& r = out.report;
  r.source = label_;
  r.format = format;
  r.original_sample_rate = sample_rate_;
  r.original_channels = channels_;
  r.original_frames = frames_;
  r.original_duration_seconds = static_cast<double>(frames_) / sample_rate_;
  r.clipped_fraction = static_cast<double>(counts_.clipped) / (static_cast<double>(frames_) * channels_);
  r.out_of_range_samples = counts_.out_of_range;
  r.out_of_range_peak = counts_.out_of_range_peak;
  double energy = 0;
  for (const float v : samples_) {
    r.peak = std::max(r.peak, std::fabs(v));
    energy += static_cast<double>(v) * v;
  }
  r.rms = std::sqrt(energy / static_cast<double>(samples_.size()));
  r.is_silent = r.rms < kSilenceRms;
  out.waveform.samples = std::move(samples_);
  out.waveform.sample_rate = kSpeechSampleRate;
  return out;
}

}  // namespace c2g2
