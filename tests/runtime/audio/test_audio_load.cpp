// Speech loading on files generated here with libsndfile: every container and
// encoding it writes, mixing, resampling, and each documented edge case.
#include <gtest/gtest.h>
#include <sndfile.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "core/error.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Channel c of frame f, as a function of (frame, channel).
using Signal = std::function<float(int64_t, int)>;

Signal tone(double hz, double rate, std::vector<double> amplitude_per_channel) {
  return [=](int64_t f, int c) {
    return static_cast<float>(amplitude_per_channel[static_cast<size_t>(c)] * std::sin(2 * kPi * hz * f / rate));
  };
}

// Writes `frames` frames in blocks, as a recorder would.
void write_sound(const std::string& path, int format, int rate, int channels, int64_t frames, const Signal& signal) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(file, nullptr) << path << ": " << sf_strerror(nullptr);
  std::vector<float> block;
  for (int64_t start = 0; start < frames; start += 65536) {
    const int64_t n = std::min<int64_t>(65536, frames - start);
    block.resize(static_cast<size_t>(n * channels));
    for (int64_t f = 0; f < n; ++f)
      for (int c = 0; c < channels; ++c) block[static_cast<size_t>(f * channels + c)] = signal(start + f, c);
    ASSERT_EQ(sf_writef_float(file, block.data(), n), n);
  }
  ASSERT_EQ(sf_close(file), 0);
}

bool can_write(int format, int rate, int channels) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  return sf_format_check(&info) != 0;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// Runs `load` and returns the error it throws, checking that it names `name`.
Error error_of(const std::function<void()>& load, const std::string& name) {
  try {
    load();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no error for " << name;
  return Error(ErrorCode::kInternal, "no error");
}

Error load_error(const std::string& path, const AudioLoadOptions& options = {}) {
  return error_of([&] { load_speech(path, options); }, path);
}

bool mentions(const Error& e, const std::string& text) { return std::string(e.what()).find(text) != std::string::npos; }

// Amplitude of the `hz` component of `x` (16 kHz) over [begin, end).
double amplitude_at(const std::vector<float>& x, double hz, size_t begin, size_t end) {
  double s = 0, c = 0;
  for (size_t n = begin; n < end; ++n) {
    s += x[n] * std::sin(2 * kPi * hz * n / kSpeechSampleRate);
    c += x[n] * std::cos(2 * kPi * hz * n / kSpeechSampleRate);
  }
  return 2 * std::hypot(s, c) / static_cast<double>(end - begin);
}

// Largest deviation from `amplitude` * sin(2 pi hz t), away from the edges
// where the resampling filter sees the zero outside the clip.
double max_error_from_tone(const std::vector<float>& x, double hz, double amplitude) {
  double worst = 0;
  for (size_t n = 200; n + 200 < x.size(); ++n)
    worst = std::max(worst, std::fabs(x[n] - amplitude * std::sin(2 * kPi * hz * n / kSpeechSampleRate)));
  return worst;
}

class AudioLoad : public ::testing::Test {
 protected:
  std::string dir = test::temp_dir("audio");
  std::string path(const std::string& name) const { return dir + "/" + name; }
};

TEST_F(AudioLoad, MixesStereoToMonoAndResamplesEveryCommonRate) {
  for (const int rate : {8000, 11025, 22050, 32000, 44100, 48000, 96000}) {
    SCOPED_TRACE(rate);
    const int64_t frames = 2 * rate + 17;
    const std::string file = path("tone_" + std::to_string(rate) + ".wav");
    write_sound(file, SF_FORMAT_WAV | SF_FORMAT_FLOAT, rate, 2, frames, tone(440, rate, {0.5, 0.3}));
    const SpeechAudio speech = load_speech(file);
    const Waveform& w = speech.waveform;
    EXPECT_EQ(w.sample_rate, 16000);
    const int64_t expected = (frames * 16000 + rate - 1) / rate;
    EXPECT_EQ(w.size(), expected);
    EXPECT_NEAR(static_cast<double>(w.size()), std::round(frames * 16000.0 / rate), 1.0);
    // The channel average, in phase: resampling adds no delay.
    EXPECT_LT(max_error_from_tone(w.samples, 440, 0.4), 1e-3);
    EXPECT_EQ(speech.report.original_sample_rate, rate);
    EXPECT_EQ(speech.report.original_channels, 2);
    EXPECT_EQ(speech.report.original_frames, frames);
    EXPECT_DOUBLE_EQ(speech.report.original_duration_seconds, static_cast<double>(frames) / rate);
    EXPECT_NE(speech.report.format.find("WAV"), std::string::npos) << speech.report.format;
    EXPECT_FALSE(speech.report.is_silent);
    EXPECT_NEAR(speech.report.rms, 0.4 / std::sqrt(2.0), 1e-3);
  }
}

// A tone that starts and ends on a zero crossing has no edge for the filter
// to ring on, so the resampled clip must follow it to its last samples.
TEST_F(AudioLoad, ResamplingKeepsTheEndOfTheClip) {
  for (const int rate : {8000, 22050, 48000}) {
    SCOPED_TRACE(rate);
    const std::string file = path("edge_" + std::to_string(rate) + ".wav");
    write_sound(file, SF_FORMAT_WAV | SF_FORMAT_FLOAT, rate, 1, rate, tone(100, rate, {0.5}));
    const std::vector<float> x = load_speech(file).waveform.samples;
    ASSERT_EQ(x.size(), 16000u);
    for (size_t n = 0; n < x.size(); ++n) ASSERT_NEAR(x[n], 0.5 * std::sin(2 * kPi * 100 * n / 16000), 5e-3) << n;
  }
}

TEST_F(AudioLoad, EveryResamplerQualityKeepsTheTone) {
  const std::string file = path("tone.wav");
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 44100, 1, 44100, tone(1000, 44100, {0.5}));
  const std::pair<ResampleQuality, double> cases[] = {
      {ResampleQuality::kBest, 1e-4}, {ResampleQuality::kMedium, 1e-3}, {ResampleQuality::kFastest, 1e-2}};
  for (const auto& [quality, tolerance] : cases) {
    AudioLoadOptions options;
    options.quality = quality;
    const Waveform w = load_speech(file, options).waveform;
    EXPECT_EQ(w.size(), 16000);
    EXPECT_LT(max_error_from_tone(w.samples, 1000, 0.5), tolerance) << static_cast<int>(quality);
  }
}

TEST_F(AudioLoad, SixteenKilohertzMonoPassesThroughUnchanged) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(-0.9f, 0.9f);
  std::vector<float> values(40000);
  for (float& v : values) v = uniform(rng);
  const std::string file = path("noise.wav");
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 16000, 1, 40000, [&](int64_t f, int) { return values[f]; });
  EXPECT_EQ(load_speech(file).waveform.samples, values);
}

TEST_F(AudioLoad, AntiphaseStereoMixesToSilence) {
  const std::string file = path("antiphase.wav");
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 44100, 2, 44100, tone(300, 44100, {0.5, -0.5}));
  const SpeechAudio speech = load_speech(file);
  EXPECT_EQ(speech.waveform.size(), 16000);
  EXPECT_EQ(speech.report.peak, 0.0f);
  EXPECT_TRUE(speech.report.is_silent);
  EXPECT_EQ(speech.report.clipped_fraction, 0.0);
}

// Every container/encoding this libsndfile build writes is read back as the
// same tone; lossy codecs get a looser amplitude check, away from their delay.
TEST_F(AudioLoad, ReadsEveryFormatLibsndfileWrites) {
  struct Case {
    const char* name;
    int format;
    double tolerance;  // on the tone's amplitude
  };
  const Case cases[] = {
      {"pcm8.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_U8, 1e-2},
      {"pcm16.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1e-4},
      {"pcm24.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, 1e-4},
      {"pcm32.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_32, 1e-4},
      {"double.wav", SF_FORMAT_WAV | SF_FORMAT_DOUBLE, 1e-4},
      {"ulaw.wav", SF_FORMAT_WAV | SF_FORMAT_ULAW, 2e-2},
      {"alaw.wav", SF_FORMAT_WAV | SF_FORMAT_ALAW, 2e-2},
      {"pcm16.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 1e-4},
      {"pcm24.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24, 1e-4},
      {"pcm16.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16, 1e-4},
      {"pcm16.caf", SF_FORMAT_CAF | SF_FORMAT_PCM_16, 1e-4},
      {"float.w64", SF_FORMAT_W64 | SF_FORMAT_FLOAT, 1e-4},
      {"vorbis.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 3e-2},
      {"opus.opus", SF_FORMAT_OGG | SF_FORMAT_OPUS, 5e-2},
      {"layer3.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 5e-2},
  };
  // The SDK promises WAV, FLAC and Ogg/Vorbis; the other codecs are optional in libsndfile builds.
  ASSERT_TRUE(can_write(SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 44100, 1)) << "libsndfile was built without FLAC";
  ASSERT_TRUE(can_write(SF_FORMAT_OGG | SF_FORMAT_VORBIS, 44100, 1)) << "libsndfile was built without Ogg/Vorbis";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const int rate = (c.format & SF_FORMAT_SUBMASK) == SF_FORMAT_OPUS ? 48000 : 44100;
    if (!can_write(c.format, rate, 1)) continue;
    const std::string file = path(c.name);
    write_sound(file, c.format, rate, 1, 2 * rate, tone(440, rate, {0.5}));
    const SpeechAudio speech = load_speech(file);
    EXPECT_EQ(speech.waveform.size(), 32000);
    EXPECT_NEAR(amplitude_at(speech.waveform.samples, 440, 8000, 24000), 0.5, c.tolerance);
  }
}

TEST_F(AudioLoad, FlacAndWavOfTheSameSamplesGiveTheSameWaveform) {
  const Signal signal = tone(523.25, 22050, {0.6, 0.2});
  write_sound(path("a.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 22050, 2, 30000, signal);
  write_sound(path("a.flac"), SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 22050, 2, 30000, signal);
  EXPECT_EQ(load_speech(path("a.wav")).waveform.samples, load_speech(path("a.flac")).waveform.samples);
}

TEST_F(AudioLoad, DecodesPcmDepthsOnLibsndfilesScale) {
  const Signal signal = tone(200, 16000, {0.7});
  write_sound(path("s24.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_24, 16000, 1, 8000, signal);
  write_sound(path("u8.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_U8, 16000, 1, 8000, signal);
  const Waveform s24 = load_speech(path("s24.wav")).waveform;
  const Waveform u8 = load_speech(path("u8.wav")).waveform;
  ASSERT_EQ(s24.size(), 8000);
  ASSERT_EQ(u8.size(), 8000);
  for (int64_t n = 0; n < 8000; ++n) {
    const float expected = signal(n, 0);
    ASSERT_NEAR(s24.samples[n], expected, 2.0 / (1 << 23)) << n;
    ASSERT_NEAR(u8.samples[n], expected, 2.0 / 128) << n;  // written with 127, read with 128 per step
    // Integer formats decode to whole multiples of their step.
    ASSERT_EQ(u8.samples[n] * 128, std::round(u8.samples[n] * 128)) << n;
  }
}

TEST_F(AudioLoad, ReportsClippingOnTheFormatsOwnFullScale) {
  const Signal square = [](int64_t f, int) { return (f / 40) % 2 ? 1.0f : -1.0f; };
  for (const int format : {SF_FORMAT_PCM_16, SF_FORMAT_PCM_U8, SF_FORMAT_ULAW, SF_FORMAT_ALAW, SF_FORMAT_FLOAT}) {
    SCOPED_TRACE(format);
    const std::string file = path("square" + std::to_string(format) + ".wav");
    write_sound(file, SF_FORMAT_WAV | format, 16000, 1, 16000, square);
    const SpeechAudio speech = load_speech(file);
    EXPECT_EQ(speech.report.clipped_fraction, 1.0);
    EXPECT_FALSE(speech.report.is_silent);
    const auto warnings = audio_warnings(speech.report);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("100.00% of the samples are clipped"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find(file), std::string::npos);
  }
  // A quarter of the frames clipped in one of two channels: 1/8 of the samples.
  const std::string partly = path("partly.wav");
  write_sound(partly, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 2, 16000,
              [&](int64_t f, int c) { return c == 1 && f < 4000 ? square(f, c) : 0.5f * std::sin(0.1f * f); });
  EXPECT_DOUBLE_EQ(load_speech(partly).report.clipped_fraction, 0.125);
}

TEST_F(AudioLoad, ReportsSilenceWithoutFailing) {
  write_sound(path("zeros.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 16000, [](int64_t, int) { return 0.0f; });
  const SpeechAudio zeros = load_speech(path("zeros.wav"));
  EXPECT_EQ(zeros.waveform.size(), 16000);
  EXPECT_TRUE(zeros.report.is_silent);
  EXPECT_EQ(zeros.report.rms, 0.0);
  const auto warnings = audio_warnings(zeros.report);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("silent"), std::string::npos) << warnings[0];

  // 16-bit dither: +-1 LSB noise is still silence.
  std::mt19937 rng(3);
  write_sound(path("dither.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 48000, 1, 48000,
              [&](int64_t, int) { return static_cast<float>(static_cast<int>(rng() % 3) - 1) / 32768.0f; });
  EXPECT_TRUE(load_speech(path("dither.wav")).report.is_silent);

  // Quiet speech level (-40 dBFS) is not.
  write_sound(path("quiet.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 16000, tone(150, 16000, {0.01}));
  const SpeechAudio quiet = load_speech(path("quiet.wav"));
  EXPECT_FALSE(quiet.report.is_silent);
  EXPECT_TRUE(audio_warnings(quiet.report).empty());
}

TEST_F(AudioLoad, RefusesFilesWithoutAudio) {
  write_sound(path("empty.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 0, [](int64_t, int) { return 0.0f; });
  const Error empty = load_error(path("empty.wav"));
  EXPECT_EQ(empty.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(mentions(empty, "0 frames")) << empty.what();

  write_bytes(path("zero_bytes.wav"), "");
  const Error zero = load_error(path("zero_bytes.wav"));
  EXPECT_EQ(zero.code(), ErrorCode::kParse);
  EXPECT_TRUE(mentions(zero, "0 bytes")) << zero.what();

  std::string garbage(5000, '\0');
  std::mt19937 rng(11);
  for (char& b : garbage) b = static_cast<char>(rng());
  write_bytes(path("garbage.wav"), garbage);
  EXPECT_EQ(load_error(path("garbage.wav")).code(), ErrorCode::kParse);
  write_bytes(path("notes.txt"), "this is not audio\n");
  EXPECT_EQ(load_error(path("notes.txt")).code(), ErrorCode::kParse);
}

TEST_F(AudioLoad, MissingFilesAndDirectoriesAreIoErrors) {
  EXPECT_EQ(load_error(path("absent.wav")).code(), ErrorCode::kIo);
  EXPECT_EQ(load_error(dir).code(), ErrorCode::kIo);
}

// libsndfile reads a cut-short file without complaint; the loader must not.
TEST_F(AudioLoad, RefusesTruncatedFilesOfEveryContainer) {
  const std::pair<const char*, int> cases[] = {
      {"cut.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16},   {"cut.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16},
      {"cut.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16}, {"cut.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS},
      {"cut.w64", SF_FORMAT_W64 | SF_FORMAT_PCM_16},
  };
  for (const auto& [name, format] : cases) {
    SCOPED_TRACE(name);
    const std::string file = path(name);
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.0f, 0.2f);  // incompressible, so a cut loses audio
    write_sound(file, format, 44100, 2, 44100, [&](int64_t, int) { return noise(rng); });
    std::filesystem::resize_file(file, std::filesystem::file_size(file) * 2 / 3);
    const Error e = load_error(file);
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_TRUE(mentions(e, "truncated")) << e.what();
  }
  // Cut inside the header.
  write_sound(path("header.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 1000, tone(100, 16000, {0.5}));
  std::filesystem::resize_file(path("header.wav"), 30);
  EXPECT_EQ(load_error(path("header.wav")).code(), ErrorCode::kParse);
}

// Streaming writers leave 0xFFFFFFFF for a size they could not know; the
// audio after the header is all there, so it is read, not refused.
TEST_F(AudioLoad, ReadsStreamedWavWithUnknownSize) {
  const std::string file = path("streamed.wav");
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 1000, tone(100, 16000, {0.5}));
  std::string bytes = bytes_of(file);
  ASSERT_EQ(bytes.compare(36, 4, "data"), 0);
  std::memset(&bytes[4], 0xff, 4);   // RIFF size
  std::memset(&bytes[40], 0xff, 4);  // data size
  write_bytes(file, bytes);
  EXPECT_EQ(load_speech(file).waveform.size(), 1000);
}

TEST_F(AudioLoad, NamesTheFirstNonFiniteSample) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  write_sound(path("nan.wav"), SF_FORMAT_WAV | SF_FORMAT_FLOAT, 16000, 2, 20000,
              [&](int64_t f, int c) { return f == 12345 && c == 1 ? nan : 0.1f; });
  const Error e = load_error(path("nan.wav"));
  EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
  for (const char* part : {"frame 12345", "0.772 s", "channel 2 of 2", "NaN"})
    EXPECT_TRUE(mentions(e, part)) << e.what();

  write_sound(path("inf.wav"), SF_FORMAT_WAV | SF_FORMAT_FLOAT, 44100, 1, 50000,
              [&](int64_t f, int) { return f == 44100 ? -inf : 0.1f; });
  const Error i = load_error(path("inf.wav"));
  EXPECT_EQ(i.code(), ErrorCode::kInvalidArgument);
  for (const char* part : {"frame 44100", "1.000 s", "infinite"}) EXPECT_TRUE(mentions(i, part)) << i.what();
}

TEST_F(AudioLoad, EnforcesTheDurationLimit) {
  write_sound(path("three.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, 8000, 1, 24000, tone(100, 8000, {0.5}));
  AudioLoadOptions options;
  options.max_duration_seconds = 2;
  const Error e = load_error(path("three.wav"), options);
  EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(mentions(e, "3.000 s") && mentions(e, "2.000 s")) << e.what();
  options.max_duration_seconds = 3;
  EXPECT_EQ(load_speech(path("three.wav"), options).waveform.size(), 48000);

  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    options.max_duration_seconds = bad;
    EXPECT_EQ(load_error(path("three.wav"), options).code(), ErrorCode::kInvalidArgument);
  }
}

// An Ogg stream cut before its end declares no length: the limit then holds
// while decoding, before the truncation is even noticed.
TEST_F(AudioLoad, EnforcesTheDurationLimitOnStreamsOfUnknownLength) {
  if (!can_write(SF_FORMAT_OGG | SF_FORMAT_VORBIS, 16000, 1)) GTEST_SKIP() << "no Ogg/Vorbis in this libsndfile";
  const std::string file = path("long.ogg");
  write_sound(file, SF_FORMAT_OGG | SF_FORMAT_VORBIS, 16000, 1, 16000 * 20, tone(300, 16000, {0.5}));
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  AudioLoadOptions options;
  options.max_duration_seconds = 5;
  const Error e = load_error(file, options);
  EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(mentions(e, "more than")) << e.what();
}

TEST_F(AudioLoad, RefusesUnsupportedSampleRates) {
  const std::string file = path("slow.wav");
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 500, 1, 500, tone(50, 500, {0.5}));
  const Error e = load_error(file);
  EXPECT_EQ(e.code(), ErrorCode::kParse);
  EXPECT_TRUE(mentions(e, "500 Hz")) << e.what();
}

TEST_F(AudioLoad, LoadsFromMemoryAsFromAFile) {
  const std::string file = path("mem.flac");
  write_sound(file, SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 44100, 2, 30000, tone(330, 44100, {0.4, 0.4}));
  const std::string bytes = bytes_of(file);
  const SpeechAudio from_memory = load_speech_from_memory(bytes.data(), bytes.size(), "pak:voice.flac");
  EXPECT_EQ(from_memory.waveform.samples, load_speech(file).waveform.samples);
  EXPECT_EQ(from_memory.report.source, "pak:voice.flac");
  EXPECT_NE(from_memory.report.format.find("FLAC"), std::string::npos) << from_memory.report.format;

  const std::string cut = bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(error_of([&] { load_speech_from_memory(cut.data(), cut.size(), "pak:cut.flac"); }, "pak:cut.flac").code(),
            ErrorCode::kParse);
  EXPECT_EQ(error_of([&] { load_speech_from_memory("RIFF", 4, "pak:tiny"); }, "pak:tiny").code(), ErrorCode::kParse);
  EXPECT_EQ(error_of([&] { load_speech_from_memory(nullptr, 0, "pak:none"); }, "pak:none").code(), ErrorCode::kParse);
  EXPECT_EQ(error_of([&] { load_speech_from_memory(nullptr, 10, "pak:null"); }, "pak:null").code(),
            ErrorCode::kInvalidArgument);
}

TEST_F(AudioLoad, ConvertsDecodedBuffersLikeFiles) {
  const int64_t frames = 12000;
  const Signal signal = tone(250, 8000, {0.3, 0.6, 0.9});
  std::vector<float> interleaved(static_cast<size_t>(frames * 3));
  for (int64_t f = 0; f < frames; ++f)
    for (int c = 0; c < 3; ++c) interleaved[static_cast<size_t>(f * 3 + c)] = signal(f, c);
  const SpeechAudio speech = convert_to_speech(interleaved.data(), frames, 3, 8000, "engine buffer");
  EXPECT_EQ(speech.waveform.size(), 24000);
  EXPECT_LT(max_error_from_tone(speech.waveform.samples, 250, 0.6), 1e-3);
  EXPECT_EQ(speech.report.source, "engine buffer");
  write_sound(path("same.wav"), SF_FORMAT_WAV | SF_FORMAT_FLOAT, 8000, 3, frames, signal);
  EXPECT_EQ(speech.waveform.samples, load_speech(path("same.wav")).waveform.samples);

  auto convert_error = [&](int64_t n, int channels, int rate, const float* data = nullptr) {
    return error_of([&] { convert_to_speech(data ? data : interleaved.data(), n, channels, rate, "buf"); }, "buf");
  };
  const Error empty = convert_error(0, 3, 8000);
  EXPECT_EQ(empty.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(mentions(empty, "0 frames")) << empty.what();
  EXPECT_EQ(convert_error(-1, 3, 8000).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(convert_error(10, 0, 8000).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(convert_error(10, 2000, 8000).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(convert_error(10, 3, 0).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(convert_error(10, 3, 2000000).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(error_of([&] { convert_to_speech(nullptr, 10, 1, 16000, "buf"); }, "buf").code(),
            ErrorCode::kInvalidArgument);
  interleaved[3 * 7 + 2] = std::numeric_limits<float>::quiet_NaN();
  const Error nan = convert_error(frames, 3, 8000);
  EXPECT_EQ(nan.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(mentions(nan, "frame 7") && mentions(nan, "channel 3 of 3")) << nan.what();
}

// An hour of 16 kHz speech (the SDK's documented scale): streamed in and
// windowed without trouble. 115 MB of 16-bit PCM on disk, 230 MB of floats.
TEST_F(AudioLoad, LoadsAnHourLongRecording) {
  const int64_t frames = int64_t{3600} * 16000;
  const std::string file = path("hour.wav");
  // A one-second tone at the start of every minute, silence in between.
  const Signal signal = [](int64_t f, int) {
    return f % (60 * 16000) < 16000 ? static_cast<float>(0.25 * std::sin(2 * kPi * 200 * f / 16000.0)) : 0.0f;
  };
  write_sound(file, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, frames, signal);
  const auto start = std::chrono::steady_clock::now();
  const SpeechAudio speech = load_speech(file);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0);
  ASSERT_EQ(speech.waveform.size(), frames);
  EXPECT_DOUBLE_EQ(speech.report.original_duration_seconds, 3600.0);
  EXPECT_FALSE(speech.report.is_silent);
  for (const int64_t f : {int64_t{4}, frames - 60 * 16000 + 4321, frames - 1})
    EXPECT_NEAR(speech.waveform.samples[static_cast<size_t>(f)], signal(f, 0), 1.0 / 32768) << f;
  const int64_t windows = window_count(speech.waveform.size());
  EXPECT_EQ(windows, 1800);
  EXPECT_EQ(window_samples(speech.waveform, windows - 1).size(), 36266u);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace c2g2
