// What AudioPlayer plays really reaches the device: openal-soft's "wave"
// backend writes the device's mix to a WAV file (configured through
// ALSOFT_CONF), which is read back and measured. Its own executable, since
// openal-soft reads its configuration once per process.
#include "audio/audio_player.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <unistd.h>

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;

// The 16-bit mono samples of a WAV file the wave backend wrote, as floats.
std::vector<float> read_pcm16_mono(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // Little-endian fields; reading past the end throws std::out_of_range.
  auto u16 = [&](size_t at) { return static_cast<uint16_t>(uint8_t(bytes.at(at)) | uint8_t(bytes.at(at + 1)) << 8); };
  auto u32 = [&](size_t at) { return static_cast<uint32_t>(u16(at) | uint32_t{u16(at + 2)} << 16); };
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0) {
    ADD_FAILURE() << path << " is not a RIFF file";
    return {};
  }
  std::vector<float> samples;
  for (size_t at = 12; at + 8 <= bytes.size(); at += 8 + u32(at + 4) + (u32(at + 4) & 1)) {
    if (std::memcmp(&bytes[at], "fmt ", 4) == 0) {
      EXPECT_EQ(u16(at + 10), 1) << "channels";
      EXPECT_EQ(u16(at + 22), 16) << "bits per sample";
    } else if (std::memcmp(&bytes[at], "data", 4) == 0) {
      const size_t count = std::min<size_t>(u32(at + 4), bytes.size() - at - 8) / 2;
      for (size_t i = 0; i < count; ++i) samples.push_back(static_cast<int16_t>(u16(at + 8 + 2 * i)) / 32768.0f);
    }
  }
  return samples;
}

float peak(const std::vector<float>& samples) {
  float highest = 0.0f;
  for (float sample : samples) highest = std::max(highest, std::fabs(sample));
  return highest;
}

// Plays a 0.4 s tone of amplitude 0.5 at `gain` and returns the peak of what
// the device wrote.
float played_peak(const fs::path& wav, float gain) {
  {
    AudioPlayer player;
    EXPECT_TRUE(player.available()) << player.unavailable_reason();
    std::vector<float> tone(6400);
    for (size_t i = 0; i < tone.size(); ++i) tone[i] = 0.5f * std::sin(2.0f * 3.14159265f * 200.0f * i / 16000.0f);
    player.load(tone, 16000);
    player.set_volume(gain);
    player.play();
    for (int i = 0; i < 200 && player.playing(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_FALSE(player.playing()) << "the tone did not finish within 2 s";
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }  // closing the device finishes the file
  return peak(read_pcm16_mono(wav));
}

TEST(AudioWaveOutput, TheToneReachesTheDeviceAtTheSetVolume) {
  const fs::path dir = fs::temp_directory_path() / ("c2g2_audio_wave_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path wav = dir / "out.wav";
  const fs::path conf = dir / "alsoft.conf";
  std::ofstream(conf) << "[general]\nchannels = mono\nsample-type = int16\nfrequency = 16000\n"
                      << "[wave]\nfile = " << wav.string() << "\n";
  setenv("ALSOFT_CONF", conf.c_str(), 1);
  setenv("ALSOFT_DRIVERS", "wave", 1);

  const float full = played_peak(wav, 1.0f);
  const float half = played_peak(wav, 0.5f);
  EXPECT_NEAR(full, 0.5f, 0.02f);  // the tone's own amplitude: a mono source on a mono device
  EXPECT_NEAR(half, 0.25f, 0.02f);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace c2g2::viewer
