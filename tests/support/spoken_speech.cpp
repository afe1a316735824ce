#include "spoken_speech.h"

#include <map>
#include <mutex>

#include "io/atomic_file.h"
#include "synthetic/speech_synth.h"
#include "synthetic/take_writer.h"
#include "test_paths.h"

namespace c2g2::test {

std::string spoken_wav(const std::string& text) {
  static std::mutex mutex;
  static std::map<std::string, std::string> made;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = made.find(text);
  if (it != made.end()) return it->second;
  const SynthesizedSpeech speech = synthesize_speech(text, SynthVoice{});
  const std::string path = temp_dir("speech") + "/speech.wav";
  write_file_atomic(path, encode_wav_pcm16(speech.waveform));
  return made.emplace(text, path).first->second;
}

}  // namespace c2g2::test
