// A gesture clip as the SDK stores and exchanges it: direction vectors of one
// skeleton, in unit space (mean_dir_vec added back) or real length, plus a
// free-form provenance record. Model-space vectors never leave the engine.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "motion/dir_vec.h"
#include "motion/skeleton.h"

namespace c2g2 {

enum class DirRepresentation { kUnit, kRealLength };

const char* representation_name(DirRepresentation representation);  // "unit" | "real_length"
std::optional<DirRepresentation> find_representation(const std::string& name);

struct Motion {
  static constexpr int64_t kMaxFrames = int64_t(10) * 3600 * 15;  // 10 hours at 15 fps
  static constexpr size_t kMaxProvenanceBytes = size_t(1) << 20;  // keys + values

  SkeletonKind skeleton = SkeletonKind::kTedExpressive;
  DirRepresentation representation = DirRepresentation::kUnit;
  double fps = 15.0;
  int64_t frames = 0;
  std::vector<float> dirs;  // frames × bones × 3, row-major
  std::map<std::string, std::string> provenance;

  const SkeletonSpec& spec() const { return skeleton_spec(skeleton); }
  // Describes the first inconsistency (sizes, non-finite values, an fps
  // outside the bounds of core/limits.h, limits, provenance that is not
  // UTF-8), or nothing when the motion is usable.
  std::optional<std::string> first_problem() const;
  // Throws kInvalidArgument "<label>: <problem>".
  void validate(const std::string& label) const;
  // Joint positions (frames × joints × 3) by the rule of the representation;
  // the multiplier applies to real-length motions only.
  std::vector<float> joint_positions(double real_length_multiplier = 1.0) const;
};

}  // namespace c2g2
