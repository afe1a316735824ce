#include "document/session_file_reader.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "document/precision_words.h"
#include "document/session_file.h"
#include "io/json_document.h"

namespace c2g2::viewer {

bool is_take_file_name(const std::string& file) {
  const std::string prefix = kTakeFilePrefix, extension = kTakeFileExtension;
  return file.size() > prefix.size() + extension.size() && file.compare(0, prefix.size(), prefix) == 0 &&
         file.compare(file.size() - extension.size(), std::string::npos, extension) == 0 &&
         file.find_first_of("/\\") == std::string::npos;
}

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string resolved_from(const fs::path& folder, const std::string& stored) {
  if (stored.empty()) return stored;
  const fs::path path(stored);
  return (path.is_absolute() ? path : folder / path).lexically_normal().string();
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

// Absent (sessions saved before it existed): the default.
Precision read_precision(const Fields& fields) {
  if (!fields.has("precision")) return Precision::kDefault;
  const std::string word = fields.string("precision");
  if (const std::optional<Precision> precision = precision_of_word(word)) return *precision;
  fields.fail_field("precision", "unknown precision '" + word + "', expected " + kPrecisionWords);
}

SamplerSettings read_settings(const Fields& fields) {
  fields.only({"sampler", "steps", "ddim_eta", "guidance_scale", "seed", "precision"});
  SamplerSettings settings;
  settings.sampler = read_sampler(fields);
  // Only what the format allows: the model's ranges are checked by the run.
  settings.steps = fields.integer("steps", 0, std::numeric_limits<int64_t>::max());
  settings.ddim_eta = fields.number("ddim_eta", 0.0, 1.0);
  // Absent (sessions saved before it existed) or null: the model's own.
  if (fields.has("guidance_scale") && !fields.required("guidance_scale").is_null())
    settings.guidance_scale = fields.number("guidance_scale", 0.0);
  settings.seed = static_cast<uint64_t>(fields.integer("seed", 0, kMaxSeed));
  settings.precision = read_precision(fields);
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

MotionHandle read_take_file(const Fields& fields, const std::string& key, const fs::path& folder,
                            const TakeFileReader& read_take) {
  const std::string reference = fields.string(key);
  if (!is_take_file_reference(reference))
    fields.fail_field(key, "'" + reference + "' is not a take file (<session>.takes/take-<...>.c2m)");
  const std::string path = (folder / reference).string();
  try {
    return read_take(path);
  } catch (const std::exception& error) {
    fields.fail_field(key, error.what());
  }
}

Take read_take(const Fields& fields, const fs::path& folder, int64_t frames, const TakeFileReader& read_file) {
  fields.only({"id", "name", "unit_motion", "real_motion", "settings", "origin"});
  Take take;
  take.id = fields.integer("id", 1, std::numeric_limits<int64_t>::max());
  take.name = fields.string("name");
  take.settings = read_settings(fields.object("settings"));
  take.origin = read_origin(fields.object("origin"), frames);
  take.unit = read_take_file(fields, "unit_motion", folder, read_file);
  if (!fields.required("real_motion").is_null()) take.real = read_take_file(fields, "real_motion", folder, read_file);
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

DocumentData read_document(const json& root, const std::string& file, const fs::path& folder,
                           const TakeFileReader& read_file) {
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
                                   data.take_shape.frames, read_file));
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

DocumentData read_session_data(const std::string& text, const std::string& session_path,
                               const TakeFileReader& read_take_file) {
  const json root = parse_json_document(text, session_path);
  const fs::path folder = fs::absolute(fs::path(session_path)).lexically_normal().parent_path();
  return read_document(root, session_path, folder, read_take_file);
}

}  // namespace c2g2::viewer
