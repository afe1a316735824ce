#include "audio/audio_player.h"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>  // ALC_CONNECTED (ALC_EXT_disconnect)

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

namespace c2g2::viewer {

struct AudioPlayer::Output {
  ALCdevice* device = nullptr;
  ALCcontext* context = nullptr;
  ALuint source = 0;
  ALuint buffer = 0;
  bool can_tell_disconnect = false;

  void make_current() const { alcMakeContextCurrent(context); }

  ~Output() {
    if (context != nullptr) {
      alcMakeContextCurrent(context);
      if (source != 0) {
        alSourceStop(source);
        alDeleteSources(1, &source);
      }
      if (buffer != 0) alDeleteBuffers(1, &buffer);
      alcMakeContextCurrent(nullptr);
      alcDestroyContext(context);
    }
    if (device != nullptr) alcCloseDevice(device);
  }
};

namespace {

std::string al_error_text(ALenum error) {
  const ALchar* text = alGetString(error);
  return text != nullptr ? text : "OpenAL error " + std::to_string(error);
}

}  // namespace

AudioPlayer::AudioPlayer(const std::string& device_name) {
  auto output = std::make_unique<Output>();
  const std::string which = device_name.empty() ? "the default audio device" : "audio device '" + device_name + "'";
  output->device = alcOpenDevice(device_name.empty() ? nullptr : device_name.c_str());
  if (output->device == nullptr) {
    unavailable_reason_ = "OpenAL could not open " + which;
    return;
  }
  output->context = alcCreateContext(output->device, nullptr);
  if (output->context == nullptr || alcMakeContextCurrent(output->context) == ALC_FALSE) {
    unavailable_reason_ = "OpenAL could not create a context on " + which;
    return;
  }
  alGetError();
  alGenSources(1, &output->source);
  if (const ALenum error = alGetError(); error != AL_NO_ERROR) {
    output->source = 0;
    unavailable_reason_ = "OpenAL could not create a source on " + which + ": " + al_error_text(error);
    return;
  }
  const bool enumerate_all = alcIsExtensionPresent(nullptr, "ALC_ENUMERATE_ALL_EXT") == ALC_TRUE;
  const ALCchar* name =
      alcGetString(output->device, enumerate_all ? ALC_ALL_DEVICES_SPECIFIER : ALC_DEVICE_SPECIFIER);
  device_name_ = name != nullptr ? name : device_name;
  output->can_tell_disconnect = alcIsExtensionPresent(output->device, "ALC_EXT_disconnect") == ALC_TRUE;
  output_ = std::move(output);
}

AudioPlayer::~AudioPlayer() = default;

void AudioPlayer::fall_back_to_clock(const std::string& reason) {
  output_.reset();
  unavailable_reason_ = reason;
  if (playing_) {
    clock_start_ = Clock::now();
    clock_start_position_ = last_position_;
  }
}

void AudioPlayer::check_connected() {
  if (!output_ || !output_->can_tell_disconnect) return;
  ALCint connected = ALC_TRUE;
  alcGetIntegerv(output_->device, ALC_CONNECTED, 1, &connected);
  if (connected == ALC_FALSE) fall_back_to_clock("the audio device '" + device_name_ + "' was disconnected");
}

void AudioPlayer::load(const std::vector<float>& samples, int sample_rate) {
  if (sample_rate < 8000 || sample_rate > 192000) {
    throw std::runtime_error("audio: sample rate " + std::to_string(sample_rate) + " is outside 8000 .. 192000");
  }
  if (samples.size() > static_cast<size_t>(INT_MAX / sizeof(int16_t))) {
    throw std::runtime_error("audio: " + std::to_string(samples.size()) +
                             " samples are too many for one OpenAL buffer");
  }
  // 16-bit PCM is the one sample format every OpenAL implementation takes.
  std::vector<int16_t> pcm(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(samples[i])) {
      throw std::runtime_error("audio: sample " + std::to_string(i) + " of " + std::to_string(samples.size()) +
                               " is not finite");
    }
    pcm[i] = static_cast<int16_t>(std::lround(std::clamp(samples[i], -1.0f, 1.0f) * 32767.0f));
  }
  stop();
  sample_rate_ = sample_rate;
  sample_count_ = static_cast<int64_t>(samples.size());
  duration_ = static_cast<double>(sample_count_) / sample_rate;
  last_position_ = 0.0;
  if (!output_) return;

  output_->make_current();
  alGetError();
  alSourcei(output_->source, AL_BUFFER, 0);
  if (output_->buffer != 0) {
    alDeleteBuffers(1, &output_->buffer);
    output_->buffer = 0;
  }
  if (pcm.empty()) return;
  alGenBuffers(1, &output_->buffer);
  alBufferData(output_->buffer, AL_FORMAT_MONO16, pcm.data(), static_cast<ALsizei>(pcm.size() * sizeof(int16_t)),
               sample_rate);
  alSourcei(output_->source, AL_BUFFER, static_cast<ALint>(output_->buffer));
  alSourcef(output_->source, AL_GAIN, volume_);
  if (const ALenum error = alGetError(); error != AL_NO_ERROR) {
    fall_back_to_clock("OpenAL could not take the audio: " + al_error_text(error));
  }
}

double AudioPlayer::clamp_time(double seconds) const {
  if (!std::isfinite(seconds)) throw std::runtime_error("audio: time is not finite");
  return std::clamp(seconds, 0.0, duration_);
}

void AudioPlayer::start_source(double seconds) {
  output_->make_current();
  alGetError();
  alSourceStop(output_->source);
  const auto offset = std::min<int64_t>(std::llround(seconds * sample_rate_), sample_count_ - 1);
  alSourcei(output_->source, AL_SAMPLE_OFFSET, static_cast<ALint>(offset));
  alSourcePlay(output_->source);
  if (const ALenum error = alGetError(); error != AL_NO_ERROR) {
    fall_back_to_clock("OpenAL could not play: " + al_error_text(error));
  }
}

void AudioPlayer::play() { play_from(paused_position_ >= duration_ ? 0.0 : paused_position_); }

void AudioPlayer::play_from(double seconds) {
  seconds = clamp_time(seconds);
  if (seconds >= duration_) {  // nothing left to play (or nothing loaded)
    playing_ = false;
    paused_position_ = last_position_ = duration_;
    return;
  }
  playing_ = true;
  last_position_ = seconds;
  clock_start_ = Clock::now();
  clock_start_position_ = seconds;
  if (output_) start_source(seconds);
}

void AudioPlayer::pause() {
  const double at = position();
  if (!playing_) return;
  playing_ = false;
  paused_position_ = at;
  if (output_) {
    output_->make_current();
    alSourcePause(output_->source);
  }
}

void AudioPlayer::stop() {
  playing_ = false;
  paused_position_ = last_position_ = 0.0;
  if (output_) {
    output_->make_current();
    alSourceStop(output_->source);
  }
}

void AudioPlayer::seek(double seconds) {
  seconds = clamp_time(seconds);
  if (playing_) {
    play_from(seconds);
  } else {
    paused_position_ = last_position_ = seconds;
  }
}

bool AudioPlayer::playing() {
  position();  // notices the end of the clip
  return playing_;
}

double AudioPlayer::position() {
  check_connected();
  if (!playing_) return last_position_ = paused_position_;
  double at = 0.0;
  if (output_) {
    output_->make_current();
    ALint state = AL_STOPPED;
    ALint offset = 0;
    alGetSourcei(output_->source, AL_SOURCE_STATE, &state);
    alGetSourcei(output_->source, AL_SAMPLE_OFFSET, &offset);
    // A playing source that stopped on its own reached the end.
    at = state == AL_STOPPED ? duration_ : static_cast<double>(offset) / sample_rate_;
  } else {
    at = clock_start_position_ + std::chrono::duration<double>(Clock::now() - clock_start_).count();
  }
  if (at >= duration_) {
    playing_ = false;
    paused_position_ = duration_;
    at = duration_;
  }
  return last_position_ = at;
}

void AudioPlayer::set_volume(float gain) {
  if (std::isnan(gain)) throw std::runtime_error("audio: volume is NaN");
  volume_ = std::clamp(gain, 0.0f, 1.0f);
  if (output_) {
    output_->make_current();
    alSourcef(output_->source, AL_GAIN, volume_);
  }
}

}  // namespace c2g2::viewer
