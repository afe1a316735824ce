// Live speech input: chunks of any size, rate and channel count give the
// 16 kHz mono the file loaders give; the format is fixed by the first chunk;
// bad samples are refused by frame and channel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "audio/speech_audio.h"
#include "core/error.h"
#include "stream/live_speech.h"

namespace c2g2 {
namespace {

std::vector<float> tone(int rate, int channels, double seconds) {
  std::vector<float> s(size_t(rate * seconds) * size_t(channels));
  for (size_t i = 0; i < s.size() / size_t(channels); ++i)
    for (int c = 0; c < channels; ++c)
      s[i * size_t(channels) + size_t(c)] = float(0.25 * std::sin(2 * M_PI * 220.0 * double(i) / rate) * (c + 1) / channels);
  return s;
}

std::vector<float> all_samples(const LiveSpeech& speech) {
  std::vector<float> out(size_t(speech.size()));
  speech.copy(0, speech.size(), out.data());
  return out;
}

void expect_refused(const std::function<void()>& body, const std::string& words) {
  try {
    body();
    ADD_FAILURE() << "accepted; expected '" << words << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(LiveSpeech, ChunkSizesDoNotChangeTheSpeech) {
  const std::vector<float> input = tone(48000, 2, 1.5);
  const int64_t frames = int64_t(input.size() / 2);
  LiveSpeech whole("whole"), chunked("chunked");
  whole.push(input.data(), frames, 48000, 2);
  whole.finish();
  for (int64_t at = 0, n = 1; at < frames; at += n, n = n * 3 % 1999 + 1)
    chunked.push(input.data() + at * 2, std::min(n, frames - at), 48000, 2);
  chunked.finish();
  EXPECT_EQ(whole.size(), speech_length(frames, 48000));
  EXPECT_EQ(all_samples(whole), all_samples(chunked));
}

TEST(LiveSpeech, SixteenKilohertzMonoPassesUnchangedAndInt16IsScaled) {
  std::vector<float> mono = tone(16000, 1, 0.25);
  LiveSpeech f("float");
  f.push(mono.data(), int64_t(mono.size()), 16000, 1);
  EXPECT_EQ(all_samples(f), mono);

  std::vector<int16_t> ints(mono.size());
  for (size_t i = 0; i < ints.size(); ++i) ints[i] = int16_t(std::lround(mono[i] * 32768.0f));
  LiveSpeech i16("int16");
  i16.push(ints.data(), int64_t(ints.size()), 16000, 1);
  const std::vector<float> back = all_samples(i16);
  ASSERT_EQ(back.size(), mono.size());
  for (size_t i = 0; i < back.size(); ++i) EXPECT_NEAR(back[i], mono[i], 1.0 / 32768);
}

TEST(LiveSpeech, CopiesZerosOutsideWhatIsKept) {
  std::vector<float> mono(100, 0.5f);
  LiveSpeech s("s");
  s.push(mono.data(), 100, 16000, 1);
  s.drop_before(40);
  EXPECT_EQ(s.first_kept(), 40);
  EXPECT_EQ(s.size(), 100);
  std::vector<float> out(8, -1.0f);
  s.copy(36, 8, out.data());
  EXPECT_EQ(out, (std::vector<float>{0, 0, 0, 0, 0.5f, 0.5f, 0.5f, 0.5f}));
  s.copy(98, 4, out.data());
  EXPECT_EQ(std::vector<float>(out.begin(), out.begin() + 4), (std::vector<float>{0.5f, 0.5f, 0, 0}));
  s.copy(-5, 2, out.data());
  EXPECT_EQ(out[0], 0.0f);
}

TEST(LiveSpeech, RefusesAnotherFormatNaNAndPushesAfterTheEnd) {
  LiveSpeech s("mic");
  std::vector<float> chunk = tone(44100, 2, 0.02);
  s.push(chunk.data(), int64_t(chunk.size() / 2), 44100, 2);
  expect_refused([&] { s.push(chunk.data(), int64_t(chunk.size() / 2), 48000, 2); },
                 "mic: a chunk of 48000 Hz, 2 channels after chunks of 44100 Hz, 2 channels");
  expect_refused([&] { s.push(chunk.data(), int64_t(chunk.size()), 44100, 1); }, "1 channels after");
  chunk[7] = NAN;
  expect_refused([&] { s.push(chunk.data(), int64_t(chunk.size() / 2), 44100, 2); }, "channel 2 of 2 is NaN");
  expect_refused([&] { s.push(chunk.data(), -1, 44100, 2); }, "a chunk of -1 frames");
  expect_refused([&] { s.push(static_cast<const float*>(nullptr), 5, 44100, 2); }, "no samples");
  expect_refused([&] { s.push(chunk.data(), 1, 100, 2); }, "sample rate 100 Hz is not supported");
  s.push(chunk.data(), 0, 44100, 2);  // an empty chunk is no mistake
  s.finish();
  expect_refused([&] { s.push(chunk.data(), 1, 44100, 2); }, "after its end");
  s.clear();
  s.push(chunk.data(), 1, 22050, 1);  // a fresh start may change the format
  EXPECT_FALSE(s.finished());
}

TEST(LiveSpeech, ClipsSamplesBeyondFullScale) {
  const std::vector<float> loud = {3.0f, -2.0f, 0.5f};
  LiveSpeech s("loud");
  s.push(loud.data(), 3, 16000, 1);
  EXPECT_EQ(all_samples(s), (std::vector<float>{1.0f, -1.0f, 0.5f}));
  EXPECT_EQ(s.out_of_range_samples(), 2);
}

}  // namespace
}  // namespace c2g2
