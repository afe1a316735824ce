// What the generating commands (generate, stream) share: their input and
// output options, the real-length output's speaker reference, the model pack they load by default and the speech they
// take (--audio FILE or --text TEXT).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "audio/speech_audio.h"
#include "gltf/gltf_animation_export.h"
#include "motion/motion.h"
#include "motion/speaker_profile.h"
#include "sampler/compute_device.h"

namespace c2g2::cli {

// --model, --audio, --text.
void add_speech_options(CLI::App& cmd, std::string& model, std::string& audio, std::string& text);
// --out (required), --character, --allow-outside-uris.
void add_output_options(CLI::App& cmd, std::string& out, std::string& character, bool& allow_outside_uris);

// --real-length, --reference FILE, --reference-frame N.
void add_real_length_options(CLI::App& cmd, bool& real_length, std::string& reference, int64_t& reference_frame);
// With --real-length the speaker --reference names (kInvalidArgument without
// one), named by its path; without it nothing.
std::optional<SpeakerProfile> real_length_speaker(bool real_length, const std::string& reference,
                                                  int64_t reference_frame);

// --isa native|avx512|avx2|portable into `isa` (the word; parse_isa reads it).
void add_isa_option(CLI::App& cmd, std::string& isa);
// --precision fp32|bf16 into `precision` (the word; parse_precision reads it).
void add_precision_option(CLI::App& cmd, std::string& precision);
// --device cpu|cuda into `device` (the word; device_option reads it).
void add_device_option(CLI::App& cmd, std::string& device);
ComputeDevice device_option(const std::string& device);  // "" = cpu

// $C2G2_MODEL, else the default model of the source tree this binary was built from.
std::string default_model_dir();

// Exactly one of `audio` (a file, any format and rate) and `text` (spoken by
// the built-in espeak-ng voice); warnings about the audio go to stderr
// unless `quiet`.
SpeechAudio input_speech(const std::string& audio, const std::string& text, bool quiet);

// The motion's gesture strokes (its motion beats, motion/motion_beats.h) and
// the speech's onsets (audio/onset_detection.h), by time, as the markers an
// exported glTF animation carries in its extras.
std::vector<TimelineMarker> gesture_markers(const Motion& motion, const Waveform& speech);

}  // namespace c2g2::cli
