// AudioPlayer without a sound card. openal-soft's "null" backend
// (ALSOFT_DRIVERS=null) mixes in real time into nothing, so real OpenAL
// playback is exercised here; a device name that does not exist gives the
// no-device path, which must keep working as a silent clock.
#include "audio/audio_player.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace c2g2::viewer {
namespace {

// openal-soft reads its configuration once, at the first OpenAL call of the
// process, so every test sets it before making a player.
void useNullBackend() { setenv("ALSOFT_DRIVERS", "null", 1); }

std::vector<float> tone(double seconds, int rate) {
  std::vector<float> samples(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.25f * std::sin(2.0f * 3.14159265f * 220.0f * i / rate);
  return samples;
}

void sleepFor(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

void expectPlaysLikeAClock(AudioPlayer& player) {
  player.load(tone(3.0, 16000), 16000);
  EXPECT_DOUBLE_EQ(player.durationSeconds(), 3.0);
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_FALSE(player.playing());

  player.play();
  EXPECT_TRUE(player.playing());
  sleepFor(0.4);
  const double playedTo = player.position();
  EXPECT_GT(playedTo, 0.15);
  EXPECT_LT(playedTo, 2.9);  // generous: the machine may be busy, but the clip has not ended

  player.pause();
  EXPECT_FALSE(player.playing());
  const double pausedAt = player.position();
  EXPECT_GE(pausedAt, playedTo);
  sleepFor(0.25);
  EXPECT_DOUBLE_EQ(player.position(), pausedAt);  // a paused clock stands still

  player.seek(2.0);
  EXPECT_DOUBLE_EQ(player.position(), 2.0);
  player.play();
  sleepFor(0.2);
  EXPECT_GT(player.position(), 2.0);
  player.stop();
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_FALSE(player.playing());
}

TEST(AudioPlayer, PlaysThroughTheNullBackend) {
  useNullBackend();
  AudioPlayer player;
  ASSERT_TRUE(player.available()) << player.unavailableReason();
  EXPECT_FALSE(player.deviceName().empty());
  expectPlaysLikeAClock(player);
}

TEST(AudioPlayer, PlaybackStopsAtTheEnd) {
  useNullBackend();
  AudioPlayer player;
  ASSERT_TRUE(player.available()) << player.unavailableReason();
  player.load(tone(0.3, 16000), 16000);
  player.playFrom(0.1);
  sleepFor(1.0);
  EXPECT_FALSE(player.playing());
  EXPECT_DOUBLE_EQ(player.position(), 0.3);
  player.play();  // from the end: starts over
  EXPECT_TRUE(player.playing());
  EXPECT_LT(player.position(), 0.29);
}

TEST(AudioPlayer, WithoutADeviceItIsASilentClock) {
  useNullBackend();
  AudioPlayer player("c2g2 no such audio device");
  EXPECT_FALSE(player.available());
  EXPECT_NE(player.unavailableReason().find("c2g2 no such audio device"), std::string::npos)
      << player.unavailableReason();
  expectPlaysLikeAClock(player);
  player.setVolume(0.5f);
  EXPECT_FLOAT_EQ(player.volume(), 0.5f);
}

TEST(AudioPlayer, WithoutADeviceOrAudioNothingHappens) {
  useNullBackend();
  AudioPlayer player("c2g2 no such audio device");
  player.play();
  player.seek(3.0);
  player.pause();
  player.stop();
  EXPECT_FALSE(player.playing());
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_DOUBLE_EQ(player.durationSeconds(), 0.0);
}

TEST(AudioPlayer, SeekAndVolumeAreClamped) {
  useNullBackend();
  AudioPlayer player;
  player.load(tone(1.0, 16000), 16000);
  player.seek(-4.0);
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  player.seek(40.0);
  EXPECT_DOUBLE_EQ(player.position(), 1.0);
  player.setVolume(3.0f);
  EXPECT_FLOAT_EQ(player.volume(), 1.0f);
  player.setVolume(-1.0f);
  EXPECT_FLOAT_EQ(player.volume(), 0.0f);
}

TEST(AudioPlayer, BadInputThrows) {
  useNullBackend();
  AudioPlayer player;
  std::vector<float> samples = tone(0.1, 16000);
  samples[40] = std::nanf("");
  try {
    player.load(samples, 16000);
    FAIL() << "a NaN sample was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("sample 40"), std::string::npos) << error.what();
  }
  EXPECT_THROW(player.load(tone(0.1, 16000), 100), std::runtime_error);
  EXPECT_THROW(player.seek(std::nan("")), std::runtime_error);
  EXPECT_THROW(player.setVolume(std::nanf("")), std::runtime_error);
  // A rejected load leaves the player as it was.
  EXPECT_DOUBLE_EQ(player.durationSeconds(), 0.0);
}

}  // namespace
}  // namespace c2g2::viewer
