#include "stream/live_speech.h"

#include <algorithm>

#include "audio/audio_report.h"
#include "audio/speech_audio.h"
#include "core/error.h"

namespace c2g2 {
namespace {

// Fast enough for an audio thread at any rate; speech loses nothing audible.
constexpr ResampleQuality kLiveQuality = ResampleQuality::kMedium;
// Bounds the scratch memory of one push whatever its size.
constexpr int64_t kBlockFrames = 1 << 14;

}  // namespace

void LiveSpeech::check_format(int sample_rate, int channels, int64_t frames) {
  if (finished_) fail(ErrorCode::kInvalidArgument, label_ + ": speech was pushed after its end (reset the stream first)");
  check_audio_layout(label_, sample_rate, channels, ErrorCode::kInvalidArgument);
  if (frames < 0) fail(ErrorCode::kInvalidArgument, label_ + ": a chunk of " + std::to_string(frames) + " frames");
  if (sample_rate_ && (*sample_rate_ != sample_rate || channels_ != channels))
    fail(ErrorCode::kInvalidArgument, label_ + ": a chunk of " + std::to_string(sample_rate) + " Hz, " +
                                          std::to_string(channels) + " channels after chunks of " +
                                          std::to_string(*sample_rate_) + " Hz, " + std::to_string(channels_) +
                                          " channels (reset the stream to change the format)");
  if (!sample_rate_) {
    sample_rate_ = sample_rate;
    channels_ = channels;
    if (sample_rate != kSpeechSampleRate)
      resampler_.emplace(static_cast<double>(kSpeechSampleRate) / sample_rate, kLiveQuality, label_);
  }
}

void LiveSpeech::push(const float* interleaved, int64_t frames, int sample_rate, int channels) {
  check_format(sample_rate, channels, frames);
  if (frames > 0 && !interleaved) fail(ErrorCode::kInvalidArgument, label_ + ": a chunk with no samples (NULL)");
  for (int64_t done = 0; done < frames; done += kBlockFrames) {
    const int64_t n = std::min(kBlockFrames, frames - done);
    mono_.resize(static_cast<size_t>(n));
    mix_to_mono(interleaved + done * channels, n, channels, sample_rate, input_frames_, label_, kClipLevel,
                mono_.data(), counts_);
    push_mono(mono_.data(), n);
  }
}

void LiveSpeech::push(const int16_t* interleaved, int64_t frames, int sample_rate, int channels) {
  check_format(sample_rate, channels, frames);
  if (frames > 0 && !interleaved) fail(ErrorCode::kInvalidArgument, label_ + ": a chunk with no samples (NULL)");
  std::vector<float> block;
  for (int64_t done = 0; done < frames; done += kBlockFrames) {
    const int64_t n = std::min(kBlockFrames, frames - done);
    block.resize(static_cast<size_t>(n * channels));
    for (size_t i = 0; i < block.size(); ++i) block[i] = static_cast<float>(interleaved[done * channels + int64_t(i)]) / 32768.0f;
    mono_.resize(static_cast<size_t>(n));
    mix_to_mono(block.data(), n, channels, sample_rate, input_frames_, label_, kClipLevel * 32767.0 / 32768.0,
                mono_.data(), counts_);
    push_mono(mono_.data(), n);
  }
}

void LiveSpeech::push_mono(const float* mono, int64_t frames) {
  input_frames_ += frames;
  if (resampler_)
    resampler_->process(mono, frames, false, samples_);
  else
    samples_.insert(samples_.end(), mono, mono + frames);
}

void LiveSpeech::finish() {
  if (finished_) return;
  finished_ = true;
  if (!sample_rate_) return;
  if (resampler_) resampler_->process(nullptr, 0, true, samples_);
  // libsamplerate may end a sample short or long of the exact length.
  const int64_t length = speech_length(input_frames_, *sample_rate_);
  samples_.resize(static_cast<size_t>(std::max<int64_t>(0, length - first_kept_)), 0.0f);
}

void LiveSpeech::copy(int64_t begin, int64_t count, float* dst) const {
  for (int64_t i = 0; i < count; ++i) {
    const int64_t at = begin + i - first_kept_;
    dst[i] = at >= 0 && at < static_cast<int64_t>(samples_.size()) ? samples_[static_cast<size_t>(at)] : 0.0f;
  }
}

void LiveSpeech::drop_before(int64_t sample) {
  const int64_t drop = std::min<int64_t>(sample - first_kept_, static_cast<int64_t>(samples_.size()));
  if (drop <= 0) return;
  samples_.erase(samples_.begin(), samples_.begin() + drop);
  first_kept_ += drop;
}

void LiveSpeech::clear() {
  sample_rate_.reset();
  channels_ = 0;
  resampler_.reset();
  samples_.clear();
  first_kept_ = 0;
  input_frames_ = 0;
  counts_ = {};
  finished_ = false;
}

}  // namespace c2g2
