// AudioPlayer: plays the session's speech (mono float samples, 16 kHz from
// c2g2_session_copy_speech) through OpenAL, and is the clock the playhead
// follows.
//
// When no device can be opened (no sound card, as on CI) or the device goes
// away, available() is false, unavailable_reason() says why, and the player
// keeps going silently: play / pause / seek / position run on the steady
// clock instead, so the playhead still moves. No call blocks, and apart from
// bad arguments (which throw std::runtime_error) none fails.
//
// Use from one thread (the UI thread). Each player has its own OpenAL device
// and context and makes it current at every call, so several may coexist.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace c2g2::viewer {

class AudioPlayer {
 public:
  // Opens the device named `device_name` (an OpenAL device specifier), or the
  // default device when it is empty.
  explicit AudioPlayer(const std::string& device_name = std::string());
  ~AudioPlayer();
  AudioPlayer(const AudioPlayer&) = delete;
  AudioPlayer& operator=(const AudioPlayer&) = delete;

  bool available() const { return output_ != nullptr; }
  const std::string& unavailable_reason() const { return unavailable_reason_; }
  const std::string& device_name() const { return device_name_; }  // the opened device's name

  // Replaces the audio (stopping playback, position 0). Throws when
  // sample_rate is outside 8000 .. 192000, a sample is not finite, or the clip
  // is too long for one OpenAL buffer.
  void load(const std::vector<float>& samples, int sample_rate);
  double duration_seconds() const { return duration_; }

  // Plays from the current position (from the start once at the end).
  void play();
  void play_from(double seconds);
  void pause();
  // Pauses and rewinds to 0.
  void stop();
  // Moves to `seconds` (clamped to the clip), playing on if playing.
  void seek(double seconds);
  // True while playing; false again once the end is reached.
  bool playing();
  // Seconds into the clip: advances with the audio clock while playing,
  // equals the duration at the end.
  double position();

  // Gain 0 .. 1 (clamped); throws on NaN.
  void set_volume(float gain);
  float volume() const { return volume_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Output;  // the OpenAL device, context, source and buffer

  // Drops the device after an OpenAL failure or a disconnect, keeping the
  // position, so playback carries on silently.
  void fall_back_to_clock(const std::string& reason);
  void check_connected();
  void start_source(double seconds);
  double clamp_time(double seconds) const;

  std::string device_name_;
  std::string unavailable_reason_;
  std::unique_ptr<Output> output_;  // null: unavailable
  int sample_rate_ = 0;
  int64_t sample_count_ = 0;
  double duration_ = 0.0;
  float volume_ = 1.0f;

  bool playing_ = false;
  double paused_position_ = 0.0;       // position while not playing
  double last_position_ = 0.0;         // what position() last said
  double clock_start_position_ = 0.0;  // silent clock: position at clock_start_
  Clock::time_point clock_start_;
};

}  // namespace c2g2::viewer
