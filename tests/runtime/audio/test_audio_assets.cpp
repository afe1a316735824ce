// Speech loading on the real recordings in ../shared/assets/speech.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/audio_windows.h"
#include "audio/speech_audio.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

TEST(AudioAssets, LoadsJfkUnchangedAtSixteenKilohertz) {
  C2G2_ASSETS_OR_SKIP(assets);
  const SpeechAudio speech = load_speech(assets + "/speech/jfk/jfk.wav");
  const AudioReport& r = speech.report;
  EXPECT_EQ(r.original_sample_rate, 16000);
  EXPECT_EQ(r.original_channels, 1);
  EXPECT_EQ(r.original_frames, 176000);
  EXPECT_DOUBLE_EQ(r.original_duration_seconds, 11.0);
  EXPECT_NE(r.format.find("Signed 16 bit PCM"), std::string::npos) << r.format;
  EXPECT_FALSE(r.is_silent);
  EXPECT_LT(r.clipped_fraction, 1e-3);
  ASSERT_EQ(speech.waveform.size(), 176000);
  // No resampling: every sample is still an exact 16-bit step.
  for (const float v : speech.waveform.samples) ASSERT_EQ(v * 32768, std::round(v * 32768));
  EXPECT_EQ(window_count(speech.waveform.size()), 6);
  EXPECT_EQ(take_frame_count(6), 184);
}

TEST(AudioAssets, LjSpeechWavAndFlacResampleToTheSameWaveform) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string base = assets + "/speech/ljspeech_LJ001-0001/LJ001-0001";
  const SpeechAudio wav = load_speech(base + ".wav");
  const SpeechAudio flac = load_speech(base + ".flac");
  EXPECT_EQ(wav.report.original_sample_rate, 22050);
  EXPECT_EQ(wav.report.original_frames, 212893);
  EXPECT_EQ(flac.report.original_frames, 212893);
  EXPECT_NE(flac.report.format.find("FLAC"), std::string::npos) << flac.report.format;
  // ceil(212893 * 16000 / 22050)
  ASSERT_EQ(wav.waveform.size(), 154481);
  // Lossless copies of one clip decode identically, so resample identically.
  EXPECT_EQ(wav.waveform.samples, flac.waveform.samples);
  EXPECT_FALSE(wav.report.is_silent);
  EXPECT_GT(wav.report.rms, 0.01);
  EXPECT_LT(wav.report.peak, 1.0f);
}

}  // namespace
}  // namespace c2g2
