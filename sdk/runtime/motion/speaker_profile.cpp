#include "motion/speaker_profile.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "motion/motion_io.h"

namespace c2g2 {
namespace {

constexpr uint64_t kMaxProfileBytes = 1 << 20;

}  // namespace

void SpeakerProfile::validate(const std::string& label) const {
  const SkeletonSpec& spec = skeleton_spec(skeleton);
  const size_t expected = static_cast<size_t>(spec.bone_count()) * 3;
  if (bone_vectors.size() != expected)
    fail(ErrorCode::kInvalidArgument, label + ": a " + spec.name + " speaker needs " + std::to_string(spec.bone_count()) +
                                          " bone vectors, got " + std::to_string(bone_vectors.size() / 3.0));
  for (int b = 0; b < spec.bone_count(); ++b) {
    const float* v = &bone_vectors[static_cast<size_t>(b) * 3];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      fail(ErrorCode::kInvalidArgument, label + ": bone " + std::to_string(b) + " is not finite");
    if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] < 1e-12f)
      fail(ErrorCode::kInvalidArgument, label + ": bone " + std::to_string(b) + " (" +
                                            spec.joint_names[static_cast<size_t>(spec.bones[b].child)] +
                                            ") has zero length");
  }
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

SpeakerProfile decode_speaker_profile(const std::string& text, const std::string& label) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // not std::exception: bad_alloc is no parse error
    fail(ErrorCode::kParse, label + ": not valid JSON (" + e.what() + ")");
  }
  auto bad = [&](const std::string& why) { fail(ErrorCode::kParse, label + ": " + why); };
  if (!j.is_object() || j.value("format", "") != SpeakerProfile::kFormat)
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
    for (int k = 0; k < 3; ++k) p.bone_vectors.push_back(v[k].get<float>());
  }
  p.validate(label);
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
    nlohmann::json head = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (head.is_object() && head.value("format", "") == SpeakerProfile::kFormat) {
      if (frame != 0) fail(ErrorCode::kInvalidArgument, path + ": a speaker profile has one frame; frame must be 0");
      return decode_speaker_profile(text, path);
    }
    return speaker_from_motion(decode_motion_json(text, path), frame, path);
  }
  return speaker_from_motion(read_motion(path), frame, path);
}

}  // namespace c2g2
