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
void use_null_backend() { setenv("ALSOFT_DRIVERS", "null", 1); }

std::vector<float> tone(double seconds, int rate) {
  std::vector<float> samples(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = 0.25f * std::sin(2.0f * 3.14159265f * 220.0f * i / rate);
  return samples;
}

void sleep_seconds(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

void expect_plays_like_a_clock(AudioPlayer& player) {
  player.load(tone(3.0, 16000), 16000);
  EXPECT_DOUBLE_EQ(player.duration_seconds(), 3.0);
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_FALSE(player.playing());

  player.play();
  EXPECT_TRUE(player.playing());
  sleep_seconds(0.4);
  const double played_to = player.position();
  EXPECT_GT(played_to, 0.15);
  EXPECT_LT(played_to, 2.9);  // generous: the machine may be busy, but the clip has not ended

  player.pause();
  EXPECT_FALSE(player.playing());
  const double paused_at = player.position();
  EXPECT_GE(paused_at, played_to);
  sleep_seconds(0.25);
  EXPECT_DOUBLE_EQ(player.position(), paused_at);  // a paused clock stands still

  player.seek(2.0);
  EXPECT_DOUBLE_EQ(player.position(), 2.0);
  player.play();
  sleep_seconds(0.2);
  EXPECT_GT(player.position(), 2.0);
  player.stop();
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_FALSE(player.playing());
}

TEST(AudioPlayer, PlaysThroughTheNullBackend) {
  use_null_backend();
  AudioPlayer player;
  ASSERT_TRUE(player.available()) << player.unavailable_reason();
  EXPECT_FALSE(player.device_name().empty());
  expect_plays_like_a_clock(player);
}

TEST(AudioPlayer, PlaybackStopsAtTheEnd) {
  use_null_backend();
  AudioPlayer player;
  ASSERT_TRUE(player.available()) << player.unavailable_reason();
  player.load(tone(0.3, 16000), 16000);
  player.play_from(0.1);
  sleep_seconds(1.0);
  EXPECT_FALSE(player.playing());
  EXPECT_DOUBLE_EQ(player.position(), 0.3);
  player.play();  // from the end: starts over
  EXPECT_TRUE(player.playing());
  EXPECT_LT(player.position(), 0.29);
}

TEST(AudioPlayer, WithoutADeviceItIsASilentClock) {
  use_null_backend();
  AudioPlayer player("c2g2 no such audio device");
  EXPECT_FALSE(player.available());
  EXPECT_NE(player.unavailable_reason().find("c2g2 no such audio device"), std::string::npos)
      << player.unavailable_reason();
  expect_plays_like_a_clock(player);
  player.set_volume(0.5f);
  EXPECT_FLOAT_EQ(player.volume(), 0.5f);
}

TEST(AudioPlayer, WithoutADeviceOrAudioNothingHappens) {
  use_null_backend();
  AudioPlayer player("c2g2 no such audio device");
  player.play();
  player.seek(3.0);
  player.pause();
  player.stop();
  EXPECT_FALSE(player.playing());
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  EXPECT_DOUBLE_EQ(player.duration_seconds(), 0.0);
}

TEST(AudioPlayer, SeekAndVolumeAreClamped) {
  use_null_backend();
  AudioPlayer player;
  player.load(tone(1.0, 16000), 16000);
  player.seek(-4.0);
  EXPECT_DOUBLE_EQ(player.position(), 0.0);
  player.seek(40.0);
  EXPECT_DOUBLE_EQ(player.position(), 1.0);
  player.set_volume(3.0f);
  EXPECT_FLOAT_EQ(player.volume(), 1.0f);
  player.set_volume(-1.0f);
  EXPECT_FLOAT_EQ(player.volume(), 0.0f);
}

TEST(AudioPlayer, BadInputThrows) {
  use_null_backend();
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
  EXPECT_THROW(player.set_volume(std::nanf("")), std::runtime_error);
  // A rejected load leaves the player as it was.
  EXPECT_DOUBLE_EQ(player.duration_seconds(), 0.0);
}

}  // namespace
}  // namespace c2g2::viewer
