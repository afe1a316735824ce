#include "speech_input.h"

#include <cstdio>
#include <cstdlib>

#include "audio/audio_report.h"
#include "core/error.h"
#include "synthetic/speech_synth.h"

namespace c2g2::cli {

std::string default_model_dir() {
  const char* env = std::getenv("C2G2_MODEL");
  return env && *env ? std::string(env) : std::string(C2G2_DEFAULT_MODEL_DIR);
}

SpeechAudio input_speech(const std::string& audio, const std::string& text, bool quiet) {
  if (audio.empty() == text.empty()) fail(ErrorCode::kInvalidArgument, "give exactly one of --audio FILE and --text TEXT");
  SpeechAudio speech;
  if (text.empty()) speech = load_speech(audio);
  else speech.waveform = synthesize_speech(text, SynthVoice{}).waveform;  // the built-in espeak-ng voice
  if (!quiet)
    for (const std::string& warning : audio_warnings(speech.report)) std::fprintf(stderr, "c2g2: warning: %s\n", warning.c_str());
  return speech;
}

}  // namespace c2g2::cli
