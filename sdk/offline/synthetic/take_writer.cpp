#include "synthetic/take_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "motion/motion_io.h"

namespace c2g2 {
namespace {

void put_le(std::string& out, uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

}  // namespace

std::string encode_wav_pcm16(const Waveform& audio) {
  const uint64_t data_bytes = static_cast<uint64_t>(audio.samples.size()) * 2;
  if (data_bytes > 0xFFFFFFFFull - 36) fail(ErrorCode::kInvalidArgument, "encode_wav_pcm16: audio too long for WAV");
  std::string out;
  out.reserve(44 + data_bytes);
  out += "RIFF";
  put_le(out, static_cast<uint32_t>(36 + data_bytes), 4);
  out += "WAVEfmt ";
  put_le(out, 16, 4);  // fmt chunk size
  put_le(out, 1, 2);   // PCM
  put_le(out, 1, 2);   // mono
  put_le(out, static_cast<uint32_t>(audio.sample_rate), 4);
  put_le(out, static_cast<uint32_t>(audio.sample_rate) * 2, 4);  // bytes per second
  put_le(out, 2, 2);                                               // block align
  put_le(out, 16, 2);                                              // bits per sample
  out += "data";
  put_le(out, static_cast<uint32_t>(data_bytes), 4);
  for (float s : audio.samples) {
    const long q = std::lround(std::clamp(s, -1.0f, 1.0f) * 32767.0f);
    put_le(out, static_cast<uint32_t>(static_cast<int16_t>(q)) & 0xFFFFu, 2);
  }
  return out;
}

std::string encode_take_json(const SyntheticTake& take) {
  nlohmann::ordered_json j;
  j["format"] = "c2g2-synthetic-take";
  j["note"] = "procedural stand-in for motion capture; not real human motion";
  j["name"] = take.name;
  j["speaker_id"] = take.speaker_id;
  j["speaker_name"] = take.speaker_name;
  j["text"] = take.text;
  j["sample_rate"] = take.audio.sample_rate;
  j["duration_s"] = take.audio.duration_seconds();
  j["fps"] = take.real.fps;
  j["frames"] = take.real.frames;
  j["words"] = nlohmann::ordered_json::array();
  for (const TimedWord& w : take.words) j["words"].push_back({w.word, w.start_s, w.end_s});
  j["syllables"] = nlohmann::ordered_json::array();
  for (const SyllableOnset& s : take.syllables)
    j["syllables"].push_back({{"time_s", s.time_s}, {"word", s.word}, {"stressed", s.stressed}});
  j["pauses"] = nlohmann::ordered_json::array();
  for (const SpeechPause& p : take.pauses) j["pauses"].push_back({p.start_s, p.end_s});
  j["strokes"] = nlohmann::ordered_json::array();
  for (const GestureStroke& s : take.strokes)
    j["strokes"].push_back({{"time_s", s.time_s},
                            {"left", s.left},
                            {"right", s.right},
                            {"amplitude", s.amplitude},
                            {"hand_shape", hand_shape_name(s.shape)}});
  return j.dump(1) + "\n";
}

void write_take_folder(const std::string& folder, const SyntheticTake& take) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) fail(ErrorCode::kIo, "write_take_folder: cannot create '" + folder + "': " + ec.message());
  const std::filesystem::path dir(folder);
  write_file_atomic((dir / "audio.wav").string(), encode_wav_pcm16(take.audio));
  write_motion((dir / "motion_real.json").string(), take.real);
  write_motion((dir / "motion_unit.json").string(), take.unit);
  write_file_atomic((dir / "take.json").string(), encode_take_json(take));
}

}  // namespace c2g2
