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
#include "io/json_document.h"

namespace c2g2::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kTakeFilePrefix = "take-";
const char* kTakeFileExtension = ".c2m";

// ---- Paths ------------------------------------------------------------------

fs::path normal_absolute(const std::string& path) { return fs::absolute(fs::path(path)).lexically_normal(); }

std::string relative_to(const fs::path& folder, const std::string& path) {
  if (path.empty()) return path;
  return normal_absolute(path).lexically_relative(folder).generic_string();
}

std::string resolved_from(const fs::path& folder, const std::string& stored) {
  if (stored.empty()) return stored;
  const fs::path path(stored);
  return (path.is_absolute() ? path : folder / path).lexically_normal().string();
}

// The names save_session gives take files: "take-<...>.c2m".
bool is_take_file_name(const std::string& file) {
  const std::string prefix = kTakeFilePrefix, extension = kTakeFileExtension;
  return file.size() > prefix.size() + extension.size() && file.compare(0, prefix.size(), prefix) == 0 &&
         file.compare(file.size() - extension.size(), std::string::npos, extension) == 0 &&
         file.find_first_of("/\\") == std::string::npos;
}

// What save_session writes for a take file: "<stem>.takes/take-<...>.c2m".
bool is_take_file_reference(const std::string& reference) {
  const size_t slash = reference.find('/');
  if (slash == std::string::npos) return false;
  const std::string folder = reference.substr(0, slash);
  const std::string folder_suffix = ".takes";
  return folder.size() > folder_suffix.size() && folder.find('\\') == std::string::npos &&
         folder.compare(folder.size() - folder_suffix.size(), std::string::npos, folder_suffix) == 0 &&
         is_take_file_name(reference.substr(slash + 1));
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
        {"seed", take.settings.seed}}},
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

// ---- Loading ----------------------------------------------------------------

// A JSON object being read, with where it is for error messages.
class Fields {
 public:
  Fields(const json& object, const std::string& file, std::string where) : object_(object), file_(file), where_(std::move(where)) {
    if (!object_.is_object()) fail("expected an object, got " + describe(object_));
  }

  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(file_ + ": " + (where_.empty() ? "" : where_ + ": ") + problem);
  }
  [[noreturn]] void fail_field(const std::string& key, const std::string& problem) const {
    throw std::runtime_error(file_ + ": " + field(key) + ": " + problem);
  }
  std::string field(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  const std::string& file() const { return file_; }

  // Every key must be one of `known`, so typos do not pass silently.
  void only(std::initializer_list<const char*> known) const {
    for (const auto& item : object_.items()) {
      bool listed = false;
      for (const char* key : known) listed = listed || item.key() == key;
      if (!listed) fail_field(item.key(), "unknown field");
    }
  }

  const json& required(const std::string& key) const {
    const auto found = object_.find(key);
    if (found == object_.end()) fail_field(key, "missing");
    return *found;
  }
  bool has(const std::string& key) const { return object_.contains(key); }

  std::string string(const std::string& key) const {
    const json& value = required(key);
    if (!value.is_string()) fail_field(key, "expected a string, got " + describe(value));
    return value.get<std::string>();
  }

  int64_t integer(const std::string& key, int64_t min, int64_t max) const {
    return integer_value(required(key), field(key), min, max);
  }

  // A finite number in [min, max] (no upper bound when max is infinite).
  double number(const std::string& key, double min, double max = std::numeric_limits<double>::infinity()) const {
    const json& value = required(key);
    if (!value.is_number()) fail_field(key, "expected a number, got " + describe(value));
    const double number = value.get<double>();
    const std::string range = std::isinf(max) ? "at least " + json(min).dump()
                                              : "in [" + json(min).dump() + ", " + json(max).dump() + "]";
    if (!std::isfinite(number) || number < min || number > max)
      fail_field(key, "value " + value.dump() + " is not " + range);
    return number;
  }

  // An integer id, or kNoTake for null.
  TakeId optional_take_id(const std::string& key) const {
    const json& value = required(key);
    if (value.is_null()) return kNoTake;
    return integer_value(value, field(key), 1, std::numeric_limits<int64_t>::max());
  }

  const json& array(const std::string& key, size_t max_items) const {
    const json& value = required(key);
    if (!value.is_array()) fail_field(key, "expected an array, got " + describe(value));
    if (value.size() > max_items)
      fail_field(key, std::to_string(value.size()) + " items is more than the limit of " + std::to_string(max_items));
    return value;
  }

  Fields object(const std::string& key) const { return Fields(required(key), file_, field(key)); }

  int64_t integer_value(const json& value, const std::string& where, int64_t min, int64_t max) const {
    const std::string range = std::to_string(min) + ".." + std::to_string(max);
    if (!value.is_number_integer())
      throw std::runtime_error(file_ + ": " + where + ": expected an integer in " + range + ", got " + describe(value));
    const bool above = value.is_number_unsigned() && value.get<uint64_t>() > static_cast<uint64_t>(max);
    if (above || value.get<int64_t>() < min || value.get<int64_t>() > max)
      throw std::runtime_error(file_ + ": " + where + ": " + value.dump() + " is outside " + range);
    return value.get<int64_t>();
  }

  static std::string describe(const json& value) {
    const std::string text = value.dump();
    return std::string(value.type_name()) + " " + (text.size() > 40 ? text.substr(0, 40) + "..." : text);
  }

 private:
  const json& object_;
  const std::string& file_;
  std::string where_;
};

Sampler read_sampler(const Fields& fields) {
  const std::string name = fields.string("sampler");
  if (name == "ddpm") return Sampler::kDdpm;
  if (name == "ddim") return Sampler::kDdim;
  fields.fail_field("sampler", "unknown sampler '" + name + "', expected 'ddpm' or 'ddim'");
}

SamplerSettings read_settings(const Fields& fields) {
  fields.only({"sampler", "steps", "ddim_eta", "guidance_scale", "seed"});
  SamplerSettings settings;
  settings.sampler = read_sampler(fields);
  // Only what the format allows: the model's ranges are checked by the run.
  settings.steps = fields.integer("steps", 0, std::numeric_limits<int64_t>::max());
  settings.ddim_eta = fields.number("ddim_eta", 0.0, 1.0);
  // Absent (sessions saved before it existed) or null: the model's own.
  if (fields.has("guidance_scale") && !fields.required("guidance_scale").is_null())
    settings.guidance_scale = fields.number("guidance_scale", 0.0);
  settings.seed = static_cast<uint64_t>(fields.integer("seed", 0, kMaxSeed));
  return settings;
}

TakeOrigin read_origin(const Fields& fields, int64_t frames) {
  const std::string kind = fields.string("kind");
  TakeOrigin origin;
  if (kind == "generated") {
    fields.only({"kind"});
  } else if (kind == "inbetween") {
    fields.only({"kind", "source_take", "begin", "end"});
    origin.kind = TakeOrigin::Kind::kInbetween;
    origin.source = fields.integer("source_take", 1, std::numeric_limits<int64_t>::max());
    origin.begin = fields.integer("begin", 0, frames);
    origin.end = fields.integer("end", 0, frames);
  } else {
    fields.fail_field("kind", "unknown origin '" + kind + "', expected 'generated' or 'inbetween'");
  }
  return origin;
}

MotionHandle read_take_file(const Fields& fields, const std::string& key, const fs::path& folder) {
  const std::string reference = fields.string(key);
  if (!is_take_file_reference(reference))
    fields.fail_field(key, "'" + reference + "' is not a take file (<session>.takes/take-<...>.c2m)");
  const std::string path = (folder / reference).string();
  try {
    return read_motion(path);
  } catch (const std::exception& error) {
    fields.fail_field(key, error.what());
  }
}

Take read_take(const Fields& fields, const fs::path& folder, int64_t frames) {
  fields.only({"id", "name", "unit_motion", "real_motion", "settings", "origin"});
  Take take;
  take.id = fields.integer("id", 1, std::numeric_limits<int64_t>::max());
  take.name = fields.string("name");
  take.settings = read_settings(fields.object("settings"));
  take.origin = read_origin(fields.object("origin"), frames);
  take.unit = read_take_file(fields, "unit_motion", folder);
  if (!fields.required("real_motion").is_null()) take.real = read_take_file(fields, "real_motion", folder);
  return take;
}

Pose read_pose(const json& bones, const std::string& file, const std::string& where, int32_t pose_dim) {
  if (!bones.is_array()) throw std::runtime_error(file + ": " + where + ": expected an array of [x, y, z] vectors");
  if (static_cast<int64_t>(bones.size()) * 3 != pose_dim)
    throw std::runtime_error(file + ": " + where + ": " + std::to_string(bones.size()) +
                             " bone vectors, the take shape has " + std::to_string(pose_dim / 3));
  Pose pose;
  for (size_t bone = 0; bone < bones.size(); ++bone) {
    const json& vector = bones[bone];
    const std::string at = where + "[" + std::to_string(bone) + "]";
    if (!vector.is_array() || vector.size() != 3)
      throw std::runtime_error(file + ": " + at + ": expected an [x, y, z] vector, got " + Fields::describe(vector));
    for (const json& component : vector) {
      const double value = component.is_number() ? component.get<double>() : NAN;
      if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max())
        throw std::runtime_error(file + ": " + at + ": expected finite numbers, got " + Fields::describe(vector));
      pose.push_back(static_cast<float>(value));
    }
  }
  return pose;
}

SpeakerChoice read_speaker(const Fields& fields, const fs::path& folder) {
  const std::string kind = fields.string("kind");
  SpeakerChoice speaker;
  if (kind == "none" || kind == "character_bones") {
    fields.only({"kind"});
    speaker.kind = kind == "none" ? SpeakerChoice::Kind::kNone : SpeakerChoice::Kind::kCharacterBones;
  } else if (kind == "motion_frame") {
    fields.only({"kind", "path", "frame"});
    speaker.kind = SpeakerChoice::Kind::kMotionFrame;
    speaker.path = resolved_from(folder, fields.string("path"));
    speaker.frame = fields.integer("frame", 0, kMaxTakeFrames - 1);
  } else if (kind == "profile") {
    fields.only({"kind", "path"});
    speaker.kind = SpeakerChoice::Kind::kProfile;
    speaker.path = resolved_from(folder, fields.string("path"));
  } else {
    fields.fail_field("kind", "unknown speaker reference '" + kind +
                                  "', expected 'none', 'character_bones', 'motion_frame' or 'profile'");
  }
  if (speaker.kind != SpeakerChoice::Kind::kNone && speaker.kind != SpeakerChoice::Kind::kCharacterBones &&
      speaker.path.empty())
    fields.fail_field("path", "must not be empty");
  return speaker;
}

DocumentData read_document(const json& root, const std::string& file, const fs::path& folder) {
  const Fields fields(root, file, "");
  if (!fields.has("format")) fields.fail("not a viewer session (no 'format' field)");
  const std::string format = fields.string("format");
  if (format != kSessionFormat)
    fields.fail_field("format", "'" + format + "' is not a viewer session (expected '" + kSessionFormat + "')");
  const int64_t version = fields.integer("format_version", 0, std::numeric_limits<int32_t>::max());
  if (version != kSessionFormatVersion)
    fields.fail_field("format_version", "version " + std::to_string(version) + " is not supported (this viewer reads " +
                                            std::to_string(kSessionFormatVersion) + ")");
  fields.only({"format", "format_version", "audio", "character", "model", "take_shape", "takes", "next_take_id",
               "current_take", "comparison_take", "pins", "pin_radius", "speaker"});

  DocumentData data;
  data.audio_path = resolved_from(folder, fields.string("audio"));
  data.character_path = resolved_from(folder, fields.string("character"));
  data.model_path = resolved_from(folder, fields.string("model"));
  const Fields shape = fields.object("take_shape");
  shape.only({"frames", "pose_dim"});
  data.take_shape.frames = shape.integer("frames", 0, kMaxTakeFrames);
  data.take_shape.pose_dim = static_cast<int32_t>(shape.integer("pose_dim", 0, kMaxPoseDim));

  const json& takes = fields.array("takes", kMaxTakes);
  for (size_t i = 0; i < takes.size(); ++i)
    data.takes.push_back(read_take(Fields(takes[i], file, "takes[" + std::to_string(i) + "]"), folder,
                                   data.take_shape.frames));
  data.next_take_id = fields.integer("next_take_id", 1, std::numeric_limits<int64_t>::max());
  data.current_take = fields.optional_take_id("current_take");
  data.comparison_take = fields.optional_take_id("comparison_take");

  const json& pins = fields.array("pins", static_cast<size_t>(kMaxTakeFrames));
  for (size_t i = 0; i < pins.size(); ++i) {
    const Fields pin(pins[i], file, "pins[" + std::to_string(i) + "]");
    pin.only({"frame", "pose"});
    const int64_t frame = pin.integer("frame", 0, kMaxTakeFrames - 1);
    if (data.pins.count(frame)) pin.fail_field("frame", "a second pin at frame " + std::to_string(frame));
    data.pins[frame] = read_pose(pin.required("pose"), file, pin.field("pose"), data.take_shape.pose_dim);
  }
  data.pin_radius = fields.integer("pin_radius", 0, std::numeric_limits<int64_t>::max());
  data.speaker = read_speaker(fields.object("speaker"), folder);
  return data;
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
  const json root = parse_json_document(text, session_path);
  const fs::path folder = normal_absolute(session_path).parent_path();
  DocumentData data = read_document(root, session_path, folder);
  try {
    return Document(std::move(data));
  } catch (const std::exception& error) {
    throw std::runtime_error(session_path + ": " + error.what());
  }
}

}  // namespace c2g2::viewer
