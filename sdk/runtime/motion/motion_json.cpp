// The .json motion format (docs/formats/motion.md, assets_schema/motion.schema.json).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/float32.h"
#include "core/limits.h"
#include "io/json_document.h"
#include "motion/motion_io.h"
#include "motion/provenance_json.h"

namespace c2g2 {
namespace {

using ordered_json = nlohmann::ordered_json;
using json = nlohmann::json;

constexpr const char* kFormat = "c2g2-motion";
constexpr int kVersion = 1;
const std::set<std::string> kKnownFields = {"format",
                                            "format_version",
                                            "skeleton",
                                            "fps",
                                            "frames",
                                            "bones",
                                            "representation",
                                            "space",
                                            "coordinate_system",
                                            "bone_pairs",
                                            "dirs",
                                            "joints",
                                            "joints_real_length_multiplier",
                                            "provenance"};

const char* space_note(DirRepresentation representation) {
  return representation == DirRepresentation::kUnit
             ? "bone direction vectors with mean_dir_vec added back (not the model's mean-subtracted space); "
               "joint[child] = joint[parent] + bone length * vector, root at the origin"
             : "real-length bone offsets joint[child] - joint[parent] (no normalisation, no mean subtraction); "
               "joint[child] = joint[parent] + multiplier * vector, root at the origin";
}

// The shortest decimal that reads back as this exact float. The reader parses
// a double and rounds it to float; the check guards the rare decimal that
// double rounding would move, which falls back to the float's exact value.
double json_number(float v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  double d = 0;
  std::from_chars(buf, end, d);
  return to_float32(d) == v ? d : static_cast<double>(v);
}

ordered_json frames_array(const float* values, int64_t frames, int per_frame) {
  ordered_json out = ordered_json::array();
  for (int64_t f = 0; f < frames; ++f) {
    ordered_json frame = ordered_json::array();
    for (int i = 0; i < per_frame; ++i) {
      const float* v = values + (f * per_frame + i) * 3;
      frame.push_back({json_number(v[0]), json_number(v[1]), json_number(v[2])});
    }
    out.push_back(std::move(frame));
  }
  return out;
}

ordered_json axes_json(const SkeletonSpec& spec) {
  return {{"x", spec.axes.x}, {"y", spec.axes.y}, {"z", spec.axes.z}, {"handedness", "right"}};
}

// One field per line, and one element per line inside top-level arrays (a
// frame of dirs or joints, a bone pair), so files diff and skim well.
std::string layout(const ordered_json& doc) {
  std::string out = "{\n";
  size_t field = 0;
  for (const auto& [key, value] : doc.items()) {
    out += "  " + json(key).dump() + ": ";
    if (value.is_array() && !value.empty()) {
      out += "[\n";
      for (size_t i = 0; i < value.size(); ++i) out += "    " + value[i].dump() + (i + 1 < value.size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += value.dump();
    }
    out += ++field < doc.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

// Field access that names the file and the field in every error.
class Reader {
 public:
  explicit Reader(const std::string& label) : label_(label) {}

  [[noreturn]] void bad(const std::string& why) const { fail(ErrorCode::kParse, label_ + ": " + why); }

  const json& field(const json& obj, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) bad(std::string("missing field '") + key + "'");
    return *it;
  }
  std::string string_field(const json& obj, const char* key) const {
    const json& v = field(obj, key);
    if (!v.is_string()) bad(std::string("field '") + key + "' must be a string, got " + v.type_name());
    return v.get<std::string>();
  }
  int64_t integer_field(const json& obj, const char* key) const {
    const json& v = field(obj, key);
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max()))
      bad(std::string("field '") + key + "' is too large");
    if (!v.is_number_integer()) bad(std::string("field '") + key + "' must be an integer, got " + v.type_name());
    return v.get<int64_t>();
  }
  double number_field(const json& obj, const char* key) const {
    const json& v = field(obj, key);
    if (!v.is_number()) bad(std::string("field '") + key + "' must be a number, got " + v.type_name());
    return v.get<double>();
  }

  // frames × per_frame × 3 nested arrays of float32-range numbers.
  std::vector<float> read_frames(const json& v, const std::string& name, int64_t frames, int per_frame) const {
    if (!v.is_array()) bad("'" + name + "' must be an array of frames, got " + v.type_name());
    if (static_cast<int64_t>(v.size()) != frames)
      bad("'" + name + "' has " + std::to_string(v.size()) + " frames, 'frames' says " + std::to_string(frames));
    std::vector<float> out;
    out.reserve(static_cast<size_t>(frames) * per_frame * 3);
    for (size_t f = 0; f < v.size(); ++f) {
      const std::string at = name + "[" + std::to_string(f) + "]";
      const json& frame = v[f];
      if (!frame.is_array() || static_cast<int>(frame.size()) != per_frame)
        bad(at + " must be an array of " + std::to_string(per_frame) + " vectors, got " + shape_of(frame));
      for (size_t i = 0; i < frame.size(); ++i) {
        const json& vec = frame[i];
        const std::string at_vec = at + "[" + std::to_string(i) + "]";
        if (!vec.is_array() || vec.size() != 3) bad(at_vec + " must be an array of 3 numbers, got " + shape_of(vec));
        for (size_t k = 0; k < 3; ++k) {
          if (!vec[k].is_number())
            bad(at_vec + "[" + std::to_string(k) + "] must be a number, got " + vec[k].type_name());
          const std::optional<float> value = to_float32(vec[k].get<double>());
          if (!value) bad(at_vec + "[" + std::to_string(k) + "] = " + vec[k].dump() + " is outside the float32 range");
          out.push_back(*value);
        }
      }
    }
    return out;
  }

 private:
  static std::string shape_of(const json& v) {
    return v.is_array() ? std::to_string(v.size()) + " elements" : std::string("a ") + v.type_name();
  }
  const std::string& label_;
};

}  // namespace

std::string encode_motion_json(const Motion& motion, const MotionWriteOptions& options) {
  motion.validate("json encoder");
  const SkeletonSpec& spec = motion.spec();
  ordered_json doc;
  doc["format"] = kFormat;
  doc["format_version"] = kVersion;
  doc["skeleton"] = spec.name;
  doc["fps"] = motion.fps;
  doc["frames"] = motion.frames;
  doc["bones"] = spec.bone_count();
  doc["representation"] = representation_name(motion.representation);
  doc["space"] = space_note(motion.representation);
  doc["coordinate_system"] = axes_json(spec);
  ordered_json pairs = ordered_json::array();
  for (const Bone& bone : spec.bones)
    pairs.push_back(
        {{"parent", spec.joint_names[bone.parent]}, {"child", spec.joint_names[bone.child]}, {"length", bone.length}});
  doc["bone_pairs"] = std::move(pairs);
  doc["dirs"] = frames_array(motion.dirs.data(), motion.frames, spec.bone_count());
  if (options.include_joints) {
    const std::vector<float> joints = motion.joint_positions(options.joints_real_length_multiplier);
    if (!std::all_of(joints.begin(), joints.end(), [](float v) { return std::isfinite(v); }))
      fail(ErrorCode::kInvalidArgument, "json encoder: joint positions overflow float32 (direction vectors too large)");
    doc["joints"] = frames_array(joints.data(), motion.frames, spec.joint_count());
    if (motion.representation == DirRepresentation::kRealLength)
      doc["joints_real_length_multiplier"] = options.joints_real_length_multiplier;
  }
  doc["provenance"] = detail::provenance_to_json(motion.provenance);
  std::string text = layout(doc);
  if (text.size() > kMaxMotionJsonBytes)
    fail(ErrorCode::kInvalidArgument, "json encoder: " + std::to_string(motion.frames) + " frames make " +
                                          std::to_string(text.size()) +
                                          " bytes of JSON, more than the reader's limit of " +
                                          std::to_string(kMaxMotionJsonBytes) + "; store long motions as .c2m");
  return text;
}

Motion decode_motion_json(const std::string& text, const std::string& label) {
  const Reader r(label);
  const json doc = parse_json_document(text, label);
  if (!doc.is_object()) r.bad(std::string("a motion file must hold a JSON object, got ") + doc.type_name());
  for (const auto& [key, value] : doc.items())
    if (!kKnownFields.count(key)) r.bad("unknown field '" + key + "'");

  const std::string format = r.string_field(doc, "format");
  if (format != kFormat) r.bad("format is '" + format + "', expected '" + kFormat + "'");
  const int64_t version = r.integer_field(doc, "format_version");
  if (version != kVersion)
    r.bad("format_version " + std::to_string(version) +
          (version > kVersion ? " is newer than this reader (1)" : " is not a valid version"));

  Motion motion;
  const std::string skeleton = r.string_field(doc, "skeleton");
  const auto kind = find_skeleton_kind(skeleton);
  if (!kind) r.bad("unknown skeleton '" + skeleton + "' (known: " + known_skeleton_names() + ")");
  motion.skeleton = *kind;
  const SkeletonSpec& spec = motion.spec();

  motion.fps = r.number_field(doc, "fps");
  if (!(motion.fps >= kMinMotionFps && motion.fps <= kMaxMotionFps))
    r.bad("fps " + doc.at("fps").dump() + " is outside [" + std::to_string(int(kMinMotionFps)) + ", " +
          std::to_string(int(kMaxMotionFps)) + "]");
  motion.frames = r.integer_field(doc, "frames");
  if (motion.frames < 1 || motion.frames > Motion::kMaxFrames)
    r.bad("frames " + std::to_string(motion.frames) + " is outside [1, " + std::to_string(Motion::kMaxFrames) + "]");
  const int64_t bones = r.integer_field(doc, "bones");
  if (bones != spec.bone_count())
    r.bad("bones is " + std::to_string(bones) + ", skeleton " + spec.name + " has " +
          std::to_string(spec.bone_count()));
  const std::string representation = r.string_field(doc, "representation");
  const auto rep = find_representation(representation);
  if (!rep) r.bad("representation '" + representation + "' is neither 'unit' nor 'real_length'");
  motion.representation = *rep;
  if (doc.contains("space") && !doc.at("space").is_string()) r.bad("field 'space' must be a string");

  const json& axes = r.field(doc, "coordinate_system");
  const ordered_json expected_axes = axes_json(spec);
  if (json(expected_axes) != axes)
    r.bad("coordinate_system " + axes.dump() + " differs from " + spec.name + "'s " + expected_axes.dump() +
          " (motions are stored in their skeleton's own axes)");

  const json& pairs = r.field(doc, "bone_pairs");
  if (!pairs.is_array() || static_cast<int64_t>(pairs.size()) != bones)
    r.bad("bone_pairs must be an array of " + std::to_string(bones) + " bones");
  for (size_t b = 0; b < pairs.size(); ++b) {
    const Bone& bone = spec.bones[b];
    const json& p = pairs[b];
    const bool ok = p.is_object() && p.size() == 3 && p.value("parent", json()) == spec.joint_names[bone.parent] &&
                    p.value("child", json()) == spec.joint_names[bone.child] && p.contains("length") &&
                    p.at("length").is_number() && p.at("length").get<double>() == bone.length;
    if (!ok)
      r.bad("bone_pairs[" + std::to_string(b) + "] is " + p.dump() + ", " + spec.name + " expects " +
            spec.joint_names[bone.parent] + " → " + spec.joint_names[bone.child] + " with length " +
            json(bone.length).dump());
  }

  motion.dirs = r.read_frames(r.field(doc, "dirs"), "dirs", motion.frames, spec.bone_count());
  // Joints are derived data for other tools: checked for shape, not used.
  if (doc.contains("joints")) r.read_frames(doc.at("joints"), "joints", motion.frames, spec.joint_count());
  const bool wants_multiplier = doc.contains("joints") && motion.representation == DirRepresentation::kRealLength;
  if (wants_multiplier != doc.contains("joints_real_length_multiplier"))
    r.bad(wants_multiplier ? "real-length joints need 'joints_real_length_multiplier'"
                           : "'joints_real_length_multiplier' belongs only with real-length joints");
  if (wants_multiplier && !std::isfinite(r.number_field(doc, "joints_real_length_multiplier")))
    r.bad("joints_real_length_multiplier must be finite");

  if (doc.contains("provenance"))
    motion.provenance = detail::provenance_from_json(doc.at("provenance"), label, "provenance");
  if (auto problem = motion.first_problem()) r.bad(*problem);
  return motion;
}

}  // namespace c2g2
