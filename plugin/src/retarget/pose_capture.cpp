#include "retarget/pose_capture.h"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "motion/rotations.h"
#include "retarget/retarget_plan.h"
#include "retarget/source_drivers.h"

namespace c2g2 {
namespace {

using D = Driver;
using Rule = BoneRule::Kind;

// The drivers a pose shows, in the canonical character frame (unset: the
// character does not drive that part).
using Captured = std::array<std::optional<glm::dvec3>, kDriverCount>;

// The rotation taking frame (a, b) to frame (a', b'): a onto a', then b's part
// across a onto b''s (a plain swing when either b has none).
glm::dquat frame_turn(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& a2, const std::optional<glm::dvec3>& b2) {
  auto frame = [](const glm::dvec3& x, const glm::dvec3& y) -> std::optional<glm::dmat3> {
    const glm::dvec3 u = glm::normalize(x);
    const glm::dvec3 v = y - glm::dot(y, u) * u;
    if (glm::length(v) < 1e-6) return std::nullopt;
    const glm::dvec3 w = glm::normalize(v);
    return glm::dmat3(u, w, glm::cross(u, w));
  };
  const auto from = frame(a, b);
  const auto to = b2 ? frame(a2, *b2) : std::nullopt;
  if (from && to) return glm::normalize(glm::quat_cast(*to * glm::transpose(*from)));
  return glm::normalize(glm::quat_cast(rotation_between(glm::normalize(a), glm::normalize(a2))));
}

Captured captured_drivers(const CharacterSkeleton& sk, const BoundRetargetMap& map, const RetargetPlan& plan,
                          const SourceDrivers::Frame& mean, const std::vector<glm::dquat>& local) {
  std::vector<glm::dquat> world, rest_world;
  std::vector<glm::dvec3> pos, rest_pos;
  sk.forward_kinematics(local, world, pos);
  sk.rest_pose(rest_world, rest_pos);
  const int hips = map[HumanoidBone::kHips];
  const glm::dquat to_canonical = glm::inverse(character_frame_at(map, rest_world[size_t(hips)], world[size_t(hips)]));
  Captured out;
  auto aimed = [&](const BoneRule& r) {
    out[size_t(r.driver)] = glm::normalize(glm::inverse(r.correction) * (to_canonical * (world[size_t(r.joint)] * r.aim_local)));
    // A palm or the shoulder line is where its reference ends up; the elbow
    // plane's reference (forward) only orients the arm towards the forearm.
    const bool reference_is_driver =
        r.secondary && (*r.secondary == D::kLeftPalm || *r.secondary == D::kRightPalm || *r.secondary == D::kShoulderLine);
    if (reference_is_driver && r.twist > 0) out[size_t(*r.secondary)] = to_canonical * (world[size_t(r.joint)] * r.twist_local);
  };
  for (const auto& rule : plan.by_joint) {
    if (!rule) continue;
    if (rule->rule == Rule::kAim) aimed(*rule);
    if (rule->rule == Rule::kSpine && rule->chain_index == 0) aimed(plan.spine);
    if (rule->rule == Rule::kHead) {
      // The head turns with the face from the mean pose: face = W_head · R_head⁻¹ in the world.
      const glm::dquat face = to_canonical * world[size_t(rule->joint)] * glm::inverse(rest_world[size_t(rule->joint)]) *
                              glm::inverse(to_canonical);
      const glm::dmat3 f = glm::mat3_cast(face) * face_frame(mean[size_t(D::kFaceForward)], mean[size_t(D::kFaceLateral)]);
      out[size_t(D::kFaceForward)] = f[2];
      out[size_t(D::kFaceLateral)] = f[0];
    }
  }
  return out;
}

bool has(const std::string& name, const char* part) { return name.find(part) != std::string::npos; }

}  // namespace

std::vector<float> capture_pose(const CharacterSkeleton& sk, const BoundRetargetMap& map, SkeletonKind ted,
                                const std::vector<glm::dquat>& rotations) {
  const SkeletonSpec& spec = skeleton_spec(ted);
  auto pose_of = [&](std::vector<float> dirs) {
    Motion m;
    m.skeleton = ted;
    m.representation = DirRepresentation::kUnit;
    m.frames = 1;
    m.dirs = std::move(dirs);
    return source_drivers(m);
  };
  // The mean pose as the retargeter reads it (its face is the reference of
  // the head's turn), and with unit bones, as this capture writes the parts
  // that follow: their turns start from the latter.
  const SourceDrivers mean = pose_of(spec.mean_dir_vec);
  std::vector<float> unit_mean_dirs(spec.mean_dir_vec.size());
  for (int i = 0; i < spec.bone_count(); ++i) {
    const float* v = spec.mean_dir_vec.data() + 3 * i;
    const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; ++k) unit_mean_dirs[size_t(3 * i + k)] = v[k] / length;
  }
  const SourceDrivers::Frame unit_mean = pose_of(unit_mean_dirs).values[0];
  const RetargetPlan plan = make_retarget_plan(mean.present, sk, map);
  const Captured got = captured_drivers(sk, map, plan, mean.mean_pose, rotations);

  // The parts that follow a driven one: the face's bones and each hand's.
  const glm::dquat face_turn =
      got[size_t(D::kFaceForward)]
          ? frame_turn(unit_mean[size_t(D::kFaceForward)], unit_mean[size_t(D::kFaceLateral)],
                       *got[size_t(D::kFaceForward)], got[size_t(D::kFaceLateral)])
          : glm::dquat(1, 0, 0, 0);
  auto hand_turn = [&](bool left) {
    auto d = [&](D l) { return size_t(left ? l : right_of(l)); };
    if (got[d(D::kLeftHand)])
      return frame_turn(unit_mean[d(D::kLeftHand)], unit_mean[d(D::kLeftPalm)], *got[d(D::kLeftHand)],
                        got[d(D::kLeftPalm)]);
    if (got[d(D::kLeftForearm)])
      return frame_turn(unit_mean[d(D::kLeftForearm)], unit_mean[d(D::kLeftPalm)], *got[d(D::kLeftForearm)],
                        std::nullopt);
    return glm::dquat(1, 0, 0, 0);
  };
  const glm::dquat hands[2] = {hand_turn(true), hand_turn(false)};

  std::vector<std::optional<D>> driver_of(size_t(spec.bone_count()));
  for (const BoneDriver& b : bone_drivers(ted))
    for (int i = 0; i < spec.bone_count(); ++i)
      if (spec.joint_names[size_t(spec.bones[size_t(i)].parent)] == b.from &&
          spec.joint_names[size_t(spec.bones[size_t(i)].child)] == b.to)
        driver_of[size_t(i)] = b.driver;

  std::vector<float> out(size_t(spec.dir_vec_width()));
  for (int i = 0; i < spec.bone_count(); ++i) {
    const std::string& child = spec.joint_names[size_t(spec.bones[size_t(i)].child)];
    const glm::dvec3 mean_dir = ted_to_character_axes(ted, unit_mean_dirs.data() + 3 * i);
    glm::dvec3 dir = mean_dir;
    if (driver_of[size_t(i)] && got[size_t(*driver_of[size_t(i)])]) {
      dir = *got[size_t(*driver_of[size_t(i)])];
    } else if (has(child, "nose") || has(child, "eye") || has(child, "ear") || has(child, "head")) {
      dir = face_turn * mean_dir;
    } else if (has(child, "thumb") || has(child, "index") || has(child, "middle") || has(child, "ring") ||
               has(child, "pinky")) {
      dir = hands[has(child, "left") ? 0 : 1] * mean_dir;
    }
    // Canonical → TED axes: the same axis flips, which are their own inverse.
    const float canonical[3] = {float(dir.x), float(dir.y), float(dir.z)};
    const glm::dvec3 t = glm::normalize(ted_to_character_axes(ted, canonical));
    out[size_t(3 * i)] = float(t.x);
    out[size_t(3 * i + 1)] = float(t.y);
    out[size_t(3 * i + 2)] = float(t.z);
  }
  return out;
}

}  // namespace c2g2
