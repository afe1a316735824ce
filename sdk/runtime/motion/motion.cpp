#include "motion/motion.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/limits.h"
#include "core/number_text.h"

namespace c2g2 {

const char* representation_name(DirRepresentation representation) {
  return representation == DirRepresentation::kUnit ? "unit" : "real_length";
}

std::optional<DirRepresentation> find_representation(const std::string& name) {
  for (DirRepresentation r : {DirRepresentation::kUnit, DirRepresentation::kRealLength})
    if (name == representation_name(r)) return r;
  return std::nullopt;
}

std::optional<std::string> Motion::first_problem() const {
  if (skeleton != SkeletonKind::kTedGesture && skeleton != SkeletonKind::kTedExpressive)
    return "invalid skeleton kind " + std::to_string(static_cast<int>(skeleton));
  if (representation != DirRepresentation::kUnit && representation != DirRepresentation::kRealLength)
    return "invalid representation " + std::to_string(static_cast<int>(representation));
  if (!(fps >= kMinMotionFps && fps <= kMaxMotionFps))
    return "fps " + short_number(fps) + " is outside [" + std::to_string(int(kMinMotionFps)) + ", " +
           std::to_string(int(kMaxMotionFps)) + "]";
  if (frames < 1) return "a motion needs at least one frame (frames is " + std::to_string(frames) + ")";
  if (frames > kMaxFrames)
    return std::to_string(frames) + " frames is more than the limit of " + std::to_string(kMaxFrames) +
           " (10 hours at 15 fps)";
  const size_t width = static_cast<size_t>(spec().dir_vec_width());
  if (dirs.size() != static_cast<size_t>(frames) * width)
    return "dirs holds " + std::to_string(dirs.size()) +
           " values, expected frames × bones × 3 = " + std::to_string(frames) + " × " + std::to_string(width / 3) +
           " × 3";
  for (size_t i = 0; i < dirs.size(); ++i)
    if (!std::isfinite(dirs[i]))
      return "dirs value at frame " + std::to_string(i / width) + ", bone " + std::to_string(i % width / 3) +
             ", axis " + "xyz"[i % 3] + " is " + (std::isnan(dirs[i]) ? "NaN" : "infinite");
  size_t provenance_bytes = 0;
  for (const auto& [key, value] : provenance) {
    if (key.empty()) return std::string("provenance has an empty key");
    provenance_bytes += key.size() + value.size();
  }
  if (provenance_bytes > kMaxProvenanceBytes)
    return "provenance holds " + std::to_string(provenance_bytes) + " bytes, more than the limit of " +
           std::to_string(kMaxProvenanceBytes);
  try {
    (void)nlohmann::json(provenance).dump();  // both file formats store it as JSON
  } catch (const nlohmann::json::exception&) {
    return std::string("provenance is not valid UTF-8");
  }
  return std::nullopt;
}

void Motion::validate(const std::string& label) const {
  if (auto problem = first_problem()) fail(ErrorCode::kInvalidArgument, label + ": " + *problem);
}

std::vector<float> Motion::joint_positions(double real_length_multiplier) const {
  validate("motion");
  return representation == DirRepresentation::kUnit
             ? dir_vec_to_joints(spec(), dirs.data(), frames)
             : real_length_to_joints(spec(), dirs.data(), frames, real_length_multiplier);
}

}  // namespace c2g2
