#include "retarget/retargeter.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "core/error.h"
#include "motion/rotations.h"
#include "retarget/body_correction.h"
#include "retarget/pose_layering.h"
#include "retarget/proportion_fit.h"
#include "retarget/retarget_plan.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;
using D = Driver;
using Rule = BoneRule::Kind;

// t of the way from no rotation to q, the short way round.
glm::dquat fraction(const glm::dquat& q, double t) { return glm::normalize(glm::slerp(glm::dquat(1, 0, 0, 0), glm::normalize(q), t)); }

double smoothstep(double lo, double hi, double x) {
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Rotation about unit axis `d` turning `u` towards `s` (both projected off d),
// scaled by `weight` and faded out where `s` nearly lies along d.
glm::dquat twist_about(const glm::dvec3& d, const glm::dvec3& u, const glm::dvec3& s, double weight) {
  const glm::dvec3 up = u - glm::dot(u, d) * d, sp = s - glm::dot(s, d) * d;
  if (glm::length(up) < 1e-9 || glm::length(sp) < 1e-9 || weight <= 0) return glm::dquat(1, 0, 0, 0);
  const double fade = smoothstep(0.1, 0.35, glm::length(sp) / std::max(glm::length(s), 1e-12));
  const double phi = std::atan2(glm::dot(glm::cross(up, sp), d), glm::dot(up, sp));
  return glm::angleAxis(phi * weight * fade, d);
}

}  // namespace

RetargetResult retarget(const SourceDrivers& src, const CharacterSkeleton& sk, const BoundRetargetMap& map,
                        const RetargetOptions& options) {
  const int n = sk.joint_count();
  const std::vector<double> weights = mask_weights(map, n, options.mask, options.weight);
  RetargetResult out;
  out.frames = src.frames;
  out.fps = src.fps;
  out.joints = n;
  std::vector<glm::dquat> base;
  base_pose(sk, options.base_clip, src.frames, src.fps, base, out.translations);
  out.rotations = base;

  const RetargetPlan plan = make_retarget_plan(src.present, sk, map);
  std::vector<glm::dquat> rest_rot;
  std::vector<glm::dvec3> rest_pos;
  sk.rest_pose(rest_rot, rest_pos);
  const int hips = map[B::kHips];
  const glm::dmat3 face_mean = face_frame(src.mean_pose[size_t(D::kFaceForward)], src.mean_pose[size_t(D::kFaceLateral)]);

  std::vector<glm::dquat> base_world, world(static_cast<size_t>(n));
  std::vector<glm::dvec3> base_pos, frame_t(static_cast<size_t>(n));
  for (int64_t f = 0; f < src.frames; ++f) {
    const size_t row = size_t(f) * size_t(n);
    const std::vector<glm::dquat> base_local(base.begin() + std::ptrdiff_t(row), base.begin() + std::ptrdiff_t(row + size_t(n)));
    std::copy(out.translations.begin() + std::ptrdiff_t(row), out.translations.begin() + std::ptrdiff_t(row + size_t(n)), frame_t.begin());
    sk.forward_kinematics(base_local, base_world, base_pos, &frame_t);
    const glm::dquat frame_q = character_frame_at(map, rest_rot[size_t(hips)], base_world[size_t(hips)]);
    auto world_dir = [&](D d, const glm::dquat& correction) { return glm::normalize(frame_q * (correction * src.at(f, d))); };
    const glm::dquat face = frame_q * glm::quat_cast(face_frame(src.at(f, D::kFaceForward), src.at(f, D::kFaceLateral)) *
                                                     glm::transpose(face_mean)) * glm::inverse(frame_q);
    glm::dquat spine_delta(1, 0, 0, 0);
    for (int j = 0; j < n; ++j) {
      const int p = sk.joints[size_t(j)].parent;
      const glm::dquat parent = p >= 0 ? world[size_t(p)] : sk.root_parent_rotation;
      glm::dquat local = base_local[size_t(j)];
      const auto& rule = plan.by_joint[size_t(j)];
      if (rule) {
        const glm::dquat inherited = parent * local;
        glm::dquat target = inherited;
        switch (rule->rule) {
          case Rule::kAim: {
            const glm::dvec3 d = world_dir(rule->driver, rule->correction);
            const glm::dquat swing = glm::quat_cast(rotation_between(glm::normalize(inherited * rule->aim_local), d));
            target = swing * inherited;
            if (rule->secondary) {
              const glm::dvec3 s = frame_q * src.at(f, *rule->secondary);
              target = twist_about(d, target * rule->twist_local, s, rule->twist) * target;
            }
            break;
          }
          case Rule::kSpine: {
            if (rule->chain_index == 0) {
              const BoneRule& s = plan.spine;
              const glm::dvec3 d = world_dir(s.driver, s.correction);
              const glm::dquat top = base_world[size_t(s.joint)];
              const glm::dquat swing = glm::quat_cast(rotation_between(glm::normalize(top * s.aim_local), d));
              spine_delta = swing;
              if (s.secondary) spine_delta = twist_about(d, swing * top * s.twist_local, frame_q * src.at(f, *s.secondary), s.twist) * swing;
            }
            target = fraction(spine_delta, 1.0 / rule->chain_size) * inherited;
            break;
          }
          case Rule::kNeck: {
            const glm::dquat chest_delta = parent * glm::inverse(p >= 0 ? base_world[size_t(p)] : sk.root_parent_rotation);
            target = glm::slerp(chest_delta, face, 0.5) * base_world[size_t(j)];
            break;
          }
          case Rule::kHead: target = face * base_world[size_t(j)]; break;
          case Rule::kDistal: {
            const int m = rule->source_joint;
            const glm::dquat bend = glm::inverse(base_local[size_t(m)]) * out.rotations[row + size_t(m)];
            local = fraction(bend, 2.0 / 3.0) * base_local[size_t(j)];
            target = parent * local;
            break;
          }
        }
        local = glm::normalize(glm::inverse(parent) * target);
      }
      out.rotations[row + size_t(j)] = local;
      world[size_t(j)] = glm::normalize(parent * local);
    }
  }
  out.rotation_animated.assign(size_t(n), 0);
  out.translation_animated.assign(size_t(n), 0);
  for (int j = 0; j < n; ++j) out.rotation_animated[size_t(j)] = weights[size_t(j)] > 0 && plan.by_joint[size_t(j)].has_value();
  // The hands are placed on the generated pose before the weight blends it in,
  // and before the body correction, which then keeps them out of the body.
  out.proportions = fit_proportions(src, sk, map, options.proportions, out);
  layer_rotations(base, weights, out.rotations);
  if (options.body) out.body_correction = correct_body_overlaps(sk, *options.body, out);
  make_continuous(out.rotations, out.frames, n);

  if (options.base_clip)
    for (const ClipChannel& c : options.base_clip->channels)
      (c.path == ClipChannel::Path::kRotation ? out.rotation_animated : out.translation_animated)[size_t(c.joint)] = 1;
  return out;
}

}  // namespace c2g2
