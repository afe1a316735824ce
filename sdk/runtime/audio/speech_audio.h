// Speech input: any file libsndfile decodes (WAV, FLAC, OGG/Vorbis, Opus,
// MP3, AIFF, ...) or an already decoded buffer, of any sample rate and
// channel count, brought to 16 kHz mono: channels averaged, then resampled
// with libsamplerate. Decoding and conversion stream in blocks, so an hour of
// 48 kHz stereo never sits in memory at its original rate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "audio/audio_report.h"
#include "audio/waveform.h"
#include "core/error.h"

namespace c2g2 {

// libsamplerate's sinc converters. kBest is the default: it is closest to the
// high-quality resampling the training data went through, and costs about a
// minute per hour of 44.1 kHz input on one core, which is small next to the
// generation itself.
enum class ResampleQuality { kBest, kMedium, kFastest };

struct AudioLoadOptions {
  // Longer input is refused before it is decoded (kInvalidArgument).
  double max_duration_seconds = 4 * 3600.0;
  ResampleQuality quality = ResampleQuality::kBest;
};

struct SpeechAudio {
  Waveform waveform;  // 16 kHz mono, ceil(frames * 16000 / rate) samples
  AudioReport report;
};

// Input sample rates outside this range are refused as unsupported.
constexpr int kMinInputSampleRate = 1000;
constexpr int kMaxInputSampleRate = 768000;
constexpr int kMaxInputChannels = 1024;  // libsndfile's own limit
// Fails with `code` naming `label` unless the rate and channel count are within the limits above.
void check_audio_layout(const std::string& label, int sample_rate, int channels, ErrorCode code);

// Errors: kIo (missing or unreadable file), kParse (not audio, unsupported,
// truncated or damaged), kInvalidArgument (no frames, a NaN or infinite
// sample, longer than the limit, bad options). Messages name `path`/`label`.
SpeechAudio load_speech(const std::string& path, const AudioLoadOptions& options = {});
SpeechAudio load_speech_from_memory(const void* data, size_t size, const std::string& label,
                                    const AudioLoadOptions& options = {});

// For audio the caller already decoded: `frames` frames of `channels`
// interleaved float samples at `sample_rate`. Same checks and report.
SpeechAudio convert_to_speech(const float* interleaved, int64_t frames, int channels, int sample_rate,
                              const std::string& label, const AudioLoadOptions& options = {});

}  // namespace c2g2
