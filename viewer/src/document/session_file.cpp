#include "document/session_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "io/file_io.h"
#include "document/motion_data.h"
#include "document/precision_words.h"
#include "document/session_file_reader.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- Paths ------------------------------------------------------------------

fs::path normal_absolute(const std::string& path) { return fs::absolute(fs::path(path)).lexically_normal(); }

std::string relative_to(const fs::path& folder, const std::string& path) {
  if (path.empty()) return path;
  return normal_absolute(path).lexically_relative(folder).generic_string();
}

// ---- Saving -----------------------------------------------------------------

// FNV-1a: take file names change exactly when their content does, so a save
// never overwrites a file the previous session still refers to.
uint64_t content_hash(const std::vector<uint8_t>& bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (const uint8_t byte : bytes) hash = (hash ^ byte) * 1099511628211ull;
  return hash;
}

std::string take_file_name(TakeId id, const char* role, const c2g2_motion* motion) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(content_hash(encode_motion(motion, C2G2_MOTION_FORMAT_C2M))));
  return kTakeFilePrefix + std::to_string(id) + "-" + role + "-" + hash + kTakeFileExtension;
}

const char* sampler_name(Sampler sampler) { return sampler == Sampler::kDdpm ? "ddpm" : "ddim"; }

const char* speaker_kind_name(SpeakerChoice::Kind kind) {
  switch (kind) {
    case SpeakerChoice::Kind::kNone: return "none";
    case SpeakerChoice::Kind::kCharacterBones: return "character_bones";
    case SpeakerChoice::Kind::kMotionFrame: return "motion_frame";
    case SpeakerChoice::Kind::kProfile: return "profile";
  }
  return "none";
}

json take_id_json(TakeId id) { return id == kNoTake ? json(nullptr) : json(id); }

json pose_json(const Pose& pose) {
  json bones = json::array();
  for (size_t i = 0; i < pose.size(); i += 3) bones.push_back({pose[i], pose[i + 1], pose[i + 2]});
  return bones;
}

json speaker_json(const SpeakerChoice& speaker, const fs::path& folder) {
  json out = {{"kind", speaker_kind_name(speaker.kind)}};
  if (speaker.kind == SpeakerChoice::Kind::kMotionFrame || speaker.kind == SpeakerChoice::Kind::kProfile)
    out["path"] = relative_to(folder, speaker.path);
  if (speaker.kind == SpeakerChoice::Kind::kMotionFrame) out["frame"] = speaker.frame;
  return out;
}

// Writes one motion into the takes folder; returns its reference in the JSON.
std::string write_take_file(const MotionHandle& motion, TakeId id, const char* role, const fs::path& takes_folder,
                            std::set<std::string>& written) {
  const std::string name = take_file_name(id, role, motion.get());
  const fs::path path = takes_folder / name;
  check(c2g2_motion_write_file(motion.get(), path.string().c_str(), 0), "saving take file " + path.string());
  written.insert(name);
  return takes_folder.filename().generic_string() + "/" + name;
}

json take_json(const Take& take, const fs::path& takes_folder, std::set<std::string>& written) {
  json origin = {{"kind", take.origin.kind == TakeOrigin::Kind::kGenerated ? "generated" : "inbetween"}};
  if (take.origin.kind == TakeOrigin::Kind::kInbetween) {
    origin["source_take"] = take.origin.source;
    origin["begin"] = take.origin.begin;
    origin["end"] = take.origin.end;
  }
  return {
      {"id", take.id},
      {"name", take.name},
      {"unit_motion", write_take_file(take.unit, take.id, "unit", takes_folder, written)},
      {"real_motion", take.real ? json(write_take_file(take.real, take.id, "real", takes_folder, written))
                                : json(nullptr)},
      {"settings",
       {{"sampler", sampler_name(take.settings.sampler)},
        {"steps", take.settings.steps},
        {"ddim_eta", take.settings.ddim_eta},
        {"guidance_scale", take.settings.guidance_scale ? json(*take.settings.guidance_scale) : json(nullptr)},
        {"seed", take.settings.seed},
        {"precision", precision_word(take.settings.precision)}}},
      {"origin", origin},
  };
}

// Take files of an earlier save that the new session no longer names.
void remove_unused_take_files(const fs::path& takes_folder, const std::set<std::string>& used) {
  std::error_code error;
  if (!fs::is_directory(takes_folder, error)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(takes_folder, error)) {
    const std::string name = entry.path().filename().string();
    if (is_take_file_name(name) && !used.count(name)) fs::remove(entry.path(), error);
  }
  if (fs::is_empty(takes_folder, error)) fs::remove(takes_folder, error);
}

}  // namespace

std::string session_takes_folder(const std::string& session_path) {
  const fs::path path = normal_absolute(session_path);
  return (path.parent_path() / (path.stem().string() + ".takes")).string();
}

void save_session(const Document& document, const std::string& session_path) {
  const fs::path path = normal_absolute(session_path);
  if (path.filename().empty() || path.stem().empty())
    throw std::runtime_error(session_path + ": a session file needs a file name");
  const fs::path folder = path.parent_path();
  if (!fs::is_directory(folder)) throw std::runtime_error(session_path + ": the folder " + folder.string() + " does not exist");
  const fs::path takes_folder = session_takes_folder(session_path);
  const DocumentData& data = document.data();

  std::set<std::string> written;
  json takes = json::array();
  if (!data.takes.empty()) {
    std::error_code error;
    fs::create_directories(takes_folder, error);
    if (error) throw std::runtime_error(takes_folder.string() + ": cannot create the takes folder: " + error.message());
  }
  for (const Take& take : data.takes) takes.push_back(take_json(take, takes_folder, written));

  json pins = json::array();
  for (const auto& [frame, pose] : data.pins) pins.push_back({{"frame", frame}, {"pose", pose_json(pose)}});

  const json root = {
      {"format", kSessionFormat},
      {"format_version", kSessionFormatVersion},
      {"audio", relative_to(folder, data.audio_path)},
      {"character", relative_to(folder, data.character_path)},
      {"model", relative_to(folder, data.model_path)},
      {"take_shape", {{"frames", data.take_shape.frames}, {"pose_dim", data.take_shape.pose_dim}}},
      {"takes", takes},
      {"next_take_id", data.next_take_id},
      {"current_take", take_id_json(data.current_take)},
      {"comparison_take", take_id_json(data.comparison_take)},
      {"pins", pins},
      {"pin_radius", data.pin_radius},
      {"speaker", speaker_json(data.speaker, folder)},
  };
  write_file_atomic(path.string(), root.dump(1) + "\n");
  remove_unused_take_files(takes_folder, written);
}

Document load_session(const std::string& session_path) {
  const std::string text = read_file_limited(session_path, kMaxSessionFileBytes);
  if (text.empty()) throw std::runtime_error(session_path + ": the file is empty");
  DocumentData data = read_session_data(text, session_path, read_motion);
  try {
    return Document(std::move(data));
  } catch (const std::exception& error) {
    throw std::runtime_error(session_path + ": " + error.what());
  }
}

}  // namespace c2g2::viewer
