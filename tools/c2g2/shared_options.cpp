#include "shared_options.h"

#include <cstdio>
#include <cstdlib>

#include "audio/audio_report.h"
#include "audio/onset_detection.h"
#include "core/error.h"
#include "motion/motion_beats.h"
#include "synthetic/speech_synth.h"

namespace c2g2::cli {

void add_speech_options(CLI::App& cmd, std::string& model, std::string& audio, std::string& text) {
  cmd.add_option("--model", model, "Model pack directory (default: the built-in model, or $C2G2_MODEL)");
  cmd.add_option("--audio", audio, "Speech: WAV, FLAC or OGG, any rate and channel count");
  cmd.add_option("--text", text, "Instead of --audio: text spoken by the built-in espeak-ng voice");
}

void add_output_options(CLI::App& cmd, std::string& out, std::string& character, bool& allow_outside_uris) {
  cmd.add_option("--out", out, "Output motion (.json, .c2m) or animated character (.glb, .gltf, .bvh)")->required();
  cmd.add_option("--character", character, "Rigged glTF humanoid to animate (default: the built-in mannequin)");
  cmd.add_flag("--allow-outside-uris", allow_outside_uris,
               "Let a .gltf character's buffer and image URIs name files outside its folder");
}

void add_real_length_options(CLI::App& cmd, bool& real_length, std::string& reference, int64_t& reference_frame) {
  cmd.add_flag("--real-length", real_length, "Output real-length bone vectors via the speaker decoder");
  cmd.add_option("--reference", reference,
                 "Speaker reference: a speaker profile (.json) or a real-length motion (.json/.c2m)");
  cmd.add_option("--reference-frame", reference_frame, "Frame of --reference to use (default 0)");
}

std::optional<SpeakerProfile> real_length_speaker(bool real_length, const std::string& reference,
                                                  int64_t reference_frame) {
  if (!real_length) return std::nullopt;
  if (reference.empty()) fail(ErrorCode::kInvalidArgument, "--real-length needs --reference FILE");
  SpeakerProfile speaker = read_speaker_reference(reference, reference_frame);
  speaker.name = reference;
  return speaker;
}

void add_isa_option(CLI::App& cmd, std::string& isa) {
  cmd.add_option("--isa", isa,
                 "The most the fused kernels may use: native (default: all the CPU has), avx512, avx2 or portable; "
                 "$C2G2_ISA caps it too")
      ->check(CLI::IsMember({"native", "avx512", "avx2", "portable"}));
}

void add_precision_option(CLI::App& cmd, std::string& precision) {
  cmd.add_option("--precision", precision,
                 "What the fused kernels' GEMMs compute in: fp32 or bf16 (where the CPU has AVX-512 bf16 or AMX; "
                 "float32 elsewhere); default: $C2G2_PRECISION, else fp32")
      ->check(CLI::IsMember({"default", "fp32", "bf16"}));
}

void add_device_option(CLI::App& cmd, std::string& device) {
  cmd.add_option("--device", device,
                 "Where the noise predictor runs: cpu (default) or cuda (a build against a CUDA libtorch; "
                 "untested on a GPU)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
}

ComputeDevice device_option(const std::string& device) {
  return device.empty() ? ComputeDevice::kCpu : find_compute_device(device).value_or(ComputeDevice::kCpu);
}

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

std::vector<TimelineMarker> gesture_markers(const Motion& motion, const Waveform& speech) {
  std::vector<TimelineMarker> markers;
  if (motion.representation == DirRepresentation::kUnit)
    for (const double t : stroke_times(motion)) markers.push_back({t, "stroke", ""});
  if (speech.size() > 0)
    for (const double t : audio::onset_times(speech.samples.data(), speech.size(),
                                             audio::librosa_onset_settings(audio::kBeatConsistencyLibrosa, speech.sample_rate)))
      markers.push_back({t, "speech_onset", ""});
  sort_markers_by_time(markers);
  return markers;
}

}  // namespace c2g2::cli
