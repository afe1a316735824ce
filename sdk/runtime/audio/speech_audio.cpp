#include "audio/speech_audio.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "audio/sound_file.h"
#include "audio/speech_converter.h"
#include "core/error.h"

namespace c2g2 {
namespace {

// Frames per read, bounded in samples so that many channels stay small.
constexpr int64_t kReadSamples = 1 << 17;

void check_options(const std::string& label, const AudioLoadOptions& options) {
  if (!(options.max_duration_seconds > 0) || !std::isfinite(options.max_duration_seconds))
    fail(ErrorCode::kInvalidArgument, label + ": max_duration_seconds must be a positive number, got " +
                                          std::to_string(options.max_duration_seconds));
}

SpeechAudio decode(SoundFile& file, const AudioLoadOptions& options) {
  check_audio_layout(file.label(), file.sample_rate(), file.channels(), ErrorCode::kParse);
  SpeechConverter converter(file.label(), file.sample_rate(), file.channels(), file.full_scale(),
                            file.declared_frames(), options);
  const int64_t block = std::max<int64_t>(1, kReadSamples / file.channels());
  std::vector<float> buffer(static_cast<size_t>(block * file.channels()));
  while (const int64_t n = file.read(buffer.data(), block)) converter.push(buffer.data(), n);
  file.check_complete();
  return converter.finish(file.format_name());
}

}  // namespace

// `code` tells a file's unsupported layout (kParse) from a caller's bad arguments.
void check_audio_layout(const std::string& label, int sample_rate, int channels, ErrorCode code) {
  if (sample_rate < kMinInputSampleRate || sample_rate > kMaxInputSampleRate)
    fail(code, label + ": sample rate " + std::to_string(sample_rate) + " Hz is not supported (" +
                   std::to_string(kMinInputSampleRate) + " to " + std::to_string(kMaxInputSampleRate) + " Hz)");
  if (channels < 1 || channels > kMaxInputChannels)
    fail(code, label + ": " + std::to_string(channels) + " channels are not supported (1 to " +
                   std::to_string(kMaxInputChannels) + ")");
}


SpeechAudio load_speech(const std::string& path, const AudioLoadOptions& options) {
  check_options(path, options);
  SoundFile file(path);
  return decode(file, options);
}

SpeechAudio load_speech_from_memory(const void* data, size_t size, const std::string& label,
                                    const AudioLoadOptions& options) {
  check_options(label, options);
  SoundFile file(data, size, label);
  return decode(file, options);
}

SpeechAudio convert_to_speech(const float* interleaved, int64_t frames, int channels, int sample_rate,
                              const std::string& label, const AudioLoadOptions& options) {
  check_options(label, options);
  check_audio_layout(label, sample_rate, channels, ErrorCode::kInvalidArgument);
  if (frames < 0 || (frames > 0 && !interleaved))
    fail(ErrorCode::kInvalidArgument, label + ": invalid buffer (" + std::to_string(frames) + " frames at " +
                                          (interleaved ? "a valid" : "a null") + " pointer)");
  SpeechConverter converter(label, sample_rate, channels, 1.0, frames, options);
  converter.push(interleaved, frames);
  return converter.finish("interleaved float samples");
}

}  // namespace c2g2
