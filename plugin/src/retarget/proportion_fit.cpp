#include "retarget/proportion_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "core/limits.h"
#include "motion/rotations.h"
#include "retarget/retarget_plan.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

// A target at full reach would straighten the arm, where the elbow's bend
// plane has no direction; the wrist stops just short of it.
constexpr double kReach = 0.995;
// How much of a down-and-back elbow the bend plane takes where the
// direction-copied arm is straight (its own plane then has no direction),
// per upper-arm length: small enough to leave any bent arm's plane as it is.
constexpr double kPoleFallback = 0.05;
// A hand counts as moved beyond this fraction of the shoulder width.
constexpr double kMovedShift = 0.01;

struct ArmJoints {
  int upper = -1, lower = -1, wrist = -1;
};

// The joints of one arm, or nullopt when the map lacks one.
std::optional<ArmJoints> arm_joints(const BoundRetargetMap& map, bool left) {
  auto usable = [&](B b) { return map[b] >= 0 && !map.ignored[size_t(b)]; };
  const B upper = left ? B::kLeftUpperArm : B::kRightUpperArm, lower = left ? B::kLeftLowerArm : B::kRightLowerArm;
  if (!usable(upper) || !usable(lower)) return std::nullopt;
  // A folded hand's wrist is where its forearm ends, at the finger bases.
  const int wrist = map.hand_folded(left) ? map.folded_forearm_end(left) : map[left ? B::kLeftHand : B::kRightHand];
  if (wrist < 0) return std::nullopt;
  return ArmJoints{map[upper], map[lower], wrist};
}

glm::dquat turn_between(const glm::dvec3& from, const glm::dvec3& to) {
  return glm::normalize(glm::quat_cast(rotation_between(glm::normalize(from), glm::normalize(to))));
}

// `v` without its component along unit `u`.
glm::dvec3 across(const glm::dvec3& v, const glm::dvec3& u) { return v - glm::dot(v, u) * u; }

// The wrist's offset from the shoulder (canonical axes) brought within
// `reach`: height and forward distance are kept and sideways reach is given
// up first; only a target still too far then shortens along its direction.
// Continuous in `v`, so smooth targets stay smooth.
glm::dvec3 within_reach(const glm::dvec3& v, double reach) {
  if (glm::length(v) <= reach) return v;
  const glm::dvec3 height_forward(0.0, v.y, v.z);
  const double rest = reach * reach - glm::dot(height_forward, height_forward);
  if (rest >= 0.0) return {std::copysign(std::sqrt(rest), v.x), v.y, v.z};
  return height_forward * (reach / glm::length(height_forward));
}

}  // namespace

const std::map<std::string, ProportionMode>& proportion_mode_names() {
  static const std::map<std::string, ProportionMode> names = {
      {"off", ProportionMode::kOff}, {"auto", ProportionMode::kAuto}, {"on", ProportionMode::kOn}};
  return names;
}

const char* proportion_mode_name(ProportionMode mode) {
  switch (mode) {
    case ProportionMode::kOff: return "off";
    case ProportionMode::kOn: return "on";
    default: return "auto";
  }
}

std::string ProportionReport::text() const {
  char line[320];
  if (!applied) {
    std::snprintf(line, sizeof line,
                  "proportions (%s): arm %.2f shoulder widths, the generated skeleton's %.2f: directions copied",
                  mode.c_str(), character_arm_ratio, source_arm_ratio);
  } else {
    std::snprintf(line, sizeof line,
                  "proportions (%s): arm %.2f shoulder widths, the generated skeleton's %.2f: hands placed by the "
                  "gesture's positions, moved on %lld of %lld frames (mean %.3f, max %.3f shoulder widths)",
                  mode.c_str(), character_arm_ratio, source_arm_ratio, static_cast<long long>(frames_moved),
                  static_cast<long long>(frames), mean_shift, max_shift);
  }
  return line;
}

namespace {

// Both arms' joints and the rest pose's shoulder width, or nullopt when the
// map lacks an arm or the shoulders coincide.
struct Shoulders {
  ArmJoints arms[2];
  std::vector<glm::dquat> rest_rot;
  std::vector<glm::dvec3> rest_pos;
  double width = 0.0;
};
std::optional<Shoulders> shoulders(const CharacterSkeleton& sk, const BoundRetargetMap& map) {
  const std::optional<ArmJoints> left = arm_joints(map, true), right = arm_joints(map, false);
  if (!left || !right) return std::nullopt;
  Shoulders out{{*left, *right}, {}, {}, 0.0};
  sk.rest_pose(out.rest_rot, out.rest_pos);
  out.width = glm::length(out.rest_pos[size_t(left->upper)] - out.rest_pos[size_t(right->upper)]);
  if (!(out.width > 1e-9)) return std::nullopt;
  return out;
}

double arm_per_width(const Shoulders& sh) {
  double arm = 0.0;
  for (const ArmJoints& a : sh.arms)
    arm += 0.5 * (glm::length(sh.rest_pos[size_t(a.lower)] - sh.rest_pos[size_t(a.upper)]) +
                  glm::length(sh.rest_pos[size_t(a.wrist)] - sh.rest_pos[size_t(a.lower)]));
  return arm / sh.width;
}

}  // namespace

std::optional<double> character_arm_per_shoulder_width(const CharacterSkeleton& sk, const BoundRetargetMap& map) {
  const std::optional<Shoulders> sh = shoulders(sk, map);
  if (!sh) return std::nullopt;
  return arm_per_width(*sh);
}

std::optional<ProportionReport> fit_proportions(const SourceDrivers& src, const CharacterSkeleton& sk,
                                                const BoundRetargetMap& map, ProportionMode mode, RetargetResult& r) {
  if (mode == ProportionMode::kOff) return std::nullopt;
  ProportionReport report;
  report.mode = proportion_mode_name(mode);
  report.frames = r.frames;
  report.source_arm_ratio = src.arm_per_shoulder_width;
  const std::optional<Shoulders> sh = shoulders(sk, map);
  report.character_arm_ratio = sh ? arm_per_width(*sh) : 0.0;
  const bool short_arms = sh && report.character_arm_ratio < (1.0 - kProportionTolerance) * src.arm_per_shoulder_width;
  report.applied = sh && (mode == ProportionMode::kOn || short_arms);
  if (!report.applied) return report;

  const std::vector<glm::dquat>& rest_rot = sh->rest_rot;
  std::optional<ArmJoints> arms[2] = {sh->arms[0], sh->arms[1]};
  const double width = sh->width;
  // Only arms the take animates (the mask's) are fitted.
  for (auto& a : arms)
    if (!r.rotation_animated[size_t(a->upper)] || !r.rotation_animated[size_t(a->lower)]) a.reset();
  const int hips = map[B::kHips];
  const size_t n = size_t(r.joints);
  std::vector<glm::dquat> world;
  std::vector<glm::dvec3> pos;
  double shift_sum = 0.0;
  for (int64_t f = 0; f < r.frames; ++f) {
    const auto row = r.rotations.begin() + std::ptrdiff_t(size_t(f) * n);
    const std::vector<glm::dvec3> t(r.translations.begin() + std::ptrdiff_t(size_t(f) * n),
                                    r.translations.begin() + std::ptrdiff_t(size_t(f) * n + n));
    double largest = 0.0;
    // One pose for both arms: they share no joints, so solving one moves
    // nothing of the other.
    sk.forward_kinematics(std::vector<glm::dquat>(row, row + std::ptrdiff_t(n)), world, pos, &t);
    const glm::dquat frame = character_frame_at(map, rest_rot[size_t(hips)], world[size_t(hips)]);
    for (int side = 0; side < 2; ++side) {
      if (!arms[side]) continue;
      const ArmJoints& a = *arms[side];
      const glm::dvec3 s = pos[size_t(a.upper)], e = pos[size_t(a.lower)], w = pos[size_t(a.wrist)];
      const double upper = glm::length(e - s), lower = glm::length(w - e);
      if (upper < 1e-9 || lower < 1e-9) continue;
      glm::dvec3 offset = within_reach(src.wrists[size_t(f)][size_t(side)] * width, kReach * (upper + lower));
      const double nearest = std::abs(upper - lower) * 1.001 + 1e-9;
      if (glm::length(offset) < nearest)
        offset = glm::length(offset) > 1e-12 ? offset * (nearest / glm::length(offset)) : glm::dvec3(0, -nearest, 0);
      const glm::dvec3 target = s + frame * offset;
      const double d = glm::length(target - s);
      const glm::dvec3 u = (target - s) / d;
      const double cos_shoulder = std::clamp((upper * upper + d * d - lower * lower) / (2 * upper * d), -1.0, 1.0);
      // The bend plane: the direction-copied elbow's, steadied where that arm is straight.
      glm::dvec3 pole = across(e - s, u);
      const glm::dvec3 fallback = across(frame * glm::normalize(glm::dvec3(0, -1, -1)), u);
      if (glm::length(fallback) > 1e-9) pole += kPoleFallback * upper * glm::normalize(fallback);
      if (glm::length(pole) < 1e-12) pole = across(frame * glm::dvec3(1, 0, 0), u);
      pole = glm::normalize(pole);
      const glm::dvec3 elbow = s + upper * (cos_shoulder * u + std::sqrt(1 - cos_shoulder * cos_shoulder) * pole);
      const glm::dquat q1 = turn_between(e - s, elbow - s);
      const glm::dquat q2 = turn_between(q1 * (w - e), target - elbow);
      // The upper arm turns by q1 in world, the forearm by q2 after it; the
      // joints between and below keep their local rotations.
      const int pu = sk.joints[size_t(a.upper)].parent, pl = sk.joints[size_t(a.lower)].parent;
      const glm::dquat above_upper = pu >= 0 ? world[size_t(pu)] : sk.root_parent_rotation;
      row[a.upper] = glm::normalize(glm::inverse(above_upper) * q1 * world[size_t(a.upper)]);
      row[a.lower] = glm::normalize(glm::inverse(q1 * world[size_t(pl)]) * q2 * q1 * world[size_t(a.lower)]);
      largest = std::max(largest, glm::length(target - w) / width);
    }
    report.frames_moved += largest > kMovedShift;
    report.max_shift = std::max(report.max_shift, largest);
    shift_sum += largest;
  }
  report.mean_shift = r.frames ? shift_sum / double(r.frames) : 0.0;
  return report;
}

}  // namespace c2g2
