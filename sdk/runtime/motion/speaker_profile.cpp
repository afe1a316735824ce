#include "motion/speaker_profile.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/float32.h"
#include "core/limits.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "motion/bone_vector_check.h"
#include "motion/motion_io.h"

namespace c2g2 {
namespace {

constexpr uint64_t kMaxProfileBytes = 1 << 20;

}  // namespace

std::optional<std::string> SpeakerProfile::first_problem() const {
  const SkeletonSpec& spec = skeleton_spec(skeleton);
  const size_t expected = static_cast<size_t>(spec.bone_count()) * 3;
  if (bone_vectors.size() != expected)
    return "a " + spec.name + " speaker needs " + std::to_string(spec.bone_count()) + " bone vectors, got " +
           std::to_string(bone_vectors.size() / 3.0);
  return bone_vector_problem(bone_vectors.data(), bone_vectors.size(), expected / 3,
                             {kMinBoneVectorLength, kMaxBoneLength});
}

void SpeakerProfile::validate(const std::string& label) const {
  if (auto problem = first_problem()) fail(ErrorCode::kInvalidArgument, label + ": " + *problem);
}

SpeakerProfile speaker_from_motion(const Motion& motion, int64_t frame, const std::string& label) {
  if (motion.representation != DirRepresentation::kRealLength)
    fail(ErrorCode::kInvalidArgument, label + ": a speaker reference must be a real-length motion, not unit vectors");
  if (frame < 0 || frame >= motion.frames)
    fail(ErrorCode::kInvalidArgument, label + ": frame " + std::to_string(frame) + " is outside its " +
                                          std::to_string(motion.frames) + " frames");
  const size_t width = static_cast<size_t>(motion.spec().bone_count()) * 3;
  SpeakerProfile p;
  p.name = label + "#" + std::to_string(frame);
  p.skeleton = motion.skeleton;
  p.bone_vectors.assign(motion.dirs.begin() + static_cast<std::ptrdiff_t>(frame * width),
                        motion.dirs.begin() + static_cast<std::ptrdiff_t>((frame + 1) * width));
  p.validate(label);
  return p;
}

std::string encode_speaker_profile(const SpeakerProfile& profile) {
  profile.validate("speaker profile");
  nlohmann::ordered_json j;
  j["format"] = SpeakerProfile::kFormat;
  j["format_version"] = SpeakerProfile::kFormatVersion;
  j["name"] = profile.name;
  j["skeleton"] = skeleton_spec(profile.skeleton).name;
  nlohmann::ordered_json bones = nlohmann::ordered_json::array();
  for (size_t b = 0; b < profile.bone_vectors.size(); b += 3)
    bones.push_back({profile.bone_vectors[b], profile.bone_vectors[b + 1], profile.bone_vectors[b + 2]});
  j["bone_vectors"] = bones;
  return j.dump(1) + "\n";
}

namespace {
// Whether `j` says it is a speaker profile; a "format" of another type (null,
// a number) says it is not.
bool is_speaker_profile(const nlohmann::json& j) {
  if (!j.is_object()) return false;
  const auto format = j.find("format");
  return format != j.end() && format->is_string() && format->get_ref<const std::string&>() == SpeakerProfile::kFormat;
}
}  // namespace

SpeakerProfile decode_speaker_profile(const std::string& text, const std::string& label) {
  nlohmann::json j = parse_json_document(text, label);
  auto bad = [&](const std::string& why) { fail(ErrorCode::kParse, label + ": " + why); };
  if (!is_speaker_profile(j))
    bad(std::string("not a speaker profile (\"format\" must be \"") + SpeakerProfile::kFormat + "\")");
  if (!j.contains("format_version") || !j["format_version"].is_number_integer() ||
      j["format_version"].get<int64_t>() != SpeakerProfile::kFormatVersion)
    bad("unsupported format_version (this SDK reads 1)");
  SpeakerProfile p;
  if (!j.contains("name") || !j["name"].is_string()) bad("field 'name' must be a string");
  p.name = j["name"].get<std::string>();
  if (!j.contains("skeleton") || !j["skeleton"].is_string()) bad("field 'skeleton' must be a string");
  const auto kind = find_skeleton_kind(j["skeleton"].get<std::string>());
  if (!kind) bad("unknown skeleton '" + j["skeleton"].get<std::string>() + "' (known: " + known_skeleton_names() + ")");
  p.skeleton = *kind;
  if (!j.contains("bone_vectors") || !j["bone_vectors"].is_array()) bad("field 'bone_vectors' must be an array");
  for (size_t b = 0; b < j["bone_vectors"].size(); ++b) {
    const auto& v = j["bone_vectors"][b];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      bad("bone_vectors[" + std::to_string(b) + "] must be an array of 3 numbers");
    for (int k = 0; k < 3; ++k) {
      const std::optional<float> x = to_float32(v[k].get<double>());
      if (!x) bad("bone " + std::to_string(b) + " holds " + v[k].dump() + ", outside the float32 range");
      p.bone_vectors.push_back(*x);
    }
  }
  if (auto problem = p.first_problem()) bad(*problem);
  return p;
}

void write_speaker_profile(const std::string& path, const SpeakerProfile& profile) {
  write_file_atomic(path, encode_speaker_profile(profile));
}

SpeakerProfile read_speaker_profile(const std::string& path) {
  return decode_speaker_profile(read_file(path, kMaxProfileBytes), path);
}

SpeakerProfile read_speaker_reference(const std::string& path, int64_t frame) {
  if (motion_format_for_path(path) == MotionFileFormat::kJson) {
    const std::string text = read_file(path, kMaxMotionJsonBytes);
    check_json_depth(text, path);
    nlohmann::json head = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (is_speaker_profile(head)) {
      if (frame != 0) fail(ErrorCode::kInvalidArgument, path + ": a speaker profile has one frame; frame must be 0");
      return decode_speaker_profile(text, path);
    }
    return speaker_from_motion(decode_motion_json(text, path), frame, path);
  }
  return speaker_from_motion(read_motion(path), frame, path);
}

}  // namespace c2g2
