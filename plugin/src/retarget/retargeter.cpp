#include "retarget/retargeter.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "core/error.h"
#include "motion/rotations.h"
#include "retarget/pose_layering.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;
using D = Driver;

// Twist weight of each source: how much of the measured twist is applied.
double twist_weight(TwistSource s) {
  switch (s) {
    case TwistSource::kRest: return 0.0;
    case TwistSource::kHalfPalm: return 0.5;
    default: return 1.0;
  }
}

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

// Orthonormal frame (left, up, forward) from a forward and a lateral direction.
glm::dmat3 face_frame(const glm::dvec3& forward, const glm::dvec3& lateral) {
  const glm::dvec3 f = glm::normalize(forward);
  glm::dvec3 l = lateral - glm::dot(lateral, f) * f;
  l = glm::length(l) > 1e-9 ? glm::normalize(l) : glm::normalize(glm::cross(glm::dvec3(0, 1, 0), f));
  return glm::dmat3(l, glm::cross(f, l), f);
}

glm::dquat correction_rotation(const glm::dvec3& deg) {
  const glm::dvec3 r = glm::radians(deg);
  return glm::angleAxis(r.z, glm::dvec3(0, 0, 1)) * glm::angleAxis(r.y, glm::dvec3(0, 1, 0)) *
         glm::angleAxis(r.x, glm::dvec3(1, 0, 0));
}

enum class Rule { kAim, kSpine, kNeck, kHead, kDistal };

// How one bone is driven, prepared from the rest pose.
struct BoneRule {
  Rule rule = Rule::kAim;
  int joint = -1;
  D driver = D::kSpine;
  std::optional<D> secondary;  // the measured twist direction
  double twist = 0.0;
  glm::dvec3 aim_local{0.0};    // segment in the joint's local frame
  glm::dvec3 twist_local{0.0};  // secondary reference in the joint's local frame
  glm::dquat correction{1, 0, 0, 0};
  int source_joint = -1;        // kDistal: the intermediate it copies
  int chain_index = 0, chain_size = 1;  // kSpine
};

struct Plan {
  std::vector<std::optional<BoneRule>> by_joint;
  BoneRule spine;  // the aim and twist of the spine chain's top (upperChest → neck)
};

glm::dvec3 to_local(const glm::dquat& world_rotation, const glm::dvec3& v) { return glm::inverse(world_rotation) * v; }

Plan make_plan(const SourceDrivers& src, const CharacterSkeleton& sk, const BoundRetargetMap& map) {
  Plan plan;
  plan.by_joint.resize(size_t(sk.joint_count()));
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
  sk.rest_pose(rot, pos);
  const glm::dvec3 forward_world = map.character_frame[2];
  auto usable = [&](B b) { return map[b] >= 0 && !map.ignored[size_t(b)]; };
  auto first_child = [&](int j) {
    for (int i = 0; i < sk.joint_count(); ++i)
      if (sk.joints[size_t(i)].parent == j && glm::length(pos[size_t(i)] - pos[size_t(j)]) > 1e-9) return i;
    return -1;
  };
  // `end_joint` >= 0 overrides the end bone (a folded hand's forearm).
  auto aim = [&](B bone, B end_bone, D driver, int end_joint = -1) {
    if (!usable(bone) || !src.present[size_t(driver)]) return;
    const int j = map[bone];
    const int end = end_joint >= 0 ? end_joint : map[end_bone] >= 0 ? map[end_bone] : first_child(j);
    if (end < 0 || glm::length(pos[size_t(end)] - pos[size_t(j)]) < 1e-9) return;
    BoneRule r;
    r.joint = j;
    r.driver = driver;
    r.aim_local = glm::normalize(to_local(rot[size_t(j)], pos[size_t(end)] - pos[size_t(j)]));
    r.correction = correction_rotation(map.rest_correction_deg[size_t(bone)]);
    const TwistSource ts = map.twist[size_t(bone)];
    r.twist = twist_weight(ts);
    const bool left = bone == B::kLeftUpperArm || bone == B::kLeftLowerArm || bone == B::kLeftHand;
    // No hand joint: the forearm turns the palm on its own.
    if (end_joint >= 0 && ts == TwistSource::kHalfPalm) r.twist = 1.0;
    const D palm = left ? D::kLeftPalm : D::kRightPalm;
    const B index = left ? B::kLeftIndexProximal : B::kRightIndexProximal;
    const B little = left ? B::kLeftLittleProximal : B::kRightLittleProximal;
    if (ts == TwistSource::kElbowPlane) {
      r.secondary = left ? D::kLeftForearm : D::kRightForearm;
      r.twist_local = to_local(rot[size_t(j)], forward_world);
    } else if ((ts == TwistSource::kPalm || ts == TwistSource::kHalfPalm) && src.present[size_t(palm)] && map[index] >= 0 &&
               map[little] >= 0) {
      r.secondary = palm;
      r.twist_local = to_local(rot[size_t(j)], pos[size_t(map[index])] - pos[size_t(map[little])]);
    } else {
      r.twist = 0.0;
    }
    plan.by_joint[size_t(j)] = r;
  };
  for (bool left : {true, false}) {
    auto b = [&](B l) { return left ? l : static_cast<B>(static_cast<int>(l) + 4); };  // arms: right = left + 4
    auto d = [&](D l) { return left ? l : right_of(l); };
    aim(b(B::kLeftShoulder), b(B::kLeftUpperArm), d(D::kLeftClavicle));
    aim(b(B::kLeftUpperArm), b(B::kLeftLowerArm), d(D::kLeftUpperArm));
    const std::vector<HumanoidBone> fingers = finger_bones(left);
    // A folded hand (no hand joint) is the forearm's joint: the forearm aims
    // at the finger bases and the hand has no rotation of its own.
    aim(b(B::kLeftLowerArm), b(B::kLeftHand), d(D::kLeftForearm), map.folded_forearm_end(left));
    if (!map.hand_folded(left)) aim(b(B::kLeftHand), fingers[6], d(D::kLeftHand));  // the middle finger's proximal
    for (int f = 0; f < 5; ++f) {
      const D first = static_cast<D>(static_cast<int>(d(D::kLeftThumb1)) + 2 * f);
      aim(fingers[size_t(3 * f)], fingers[size_t(3 * f + 1)], first);
      aim(fingers[size_t(3 * f + 1)], fingers[size_t(3 * f + 2)], static_cast<D>(static_cast<int>(first) + 1));
      const B distal = fingers[size_t(3 * f + 2)], middle = fingers[size_t(3 * f + 1)];
      if (usable(distal) && map[middle] >= 0 && plan.by_joint[size_t(map[middle])]) {
        BoneRule r;
        r.rule = Rule::kDistal;
        r.joint = map[distal];
        r.source_joint = map[middle];
        plan.by_joint[size_t(r.joint)] = r;
      }
    }
  }
  // The spine: one aim for the top of the chain, spread over its members.
  std::vector<int> chain;
  for (B bone : {B::kSpine, B::kChest, B::kUpperChest})
    if (usable(bone)) chain.push_back(map[bone]);
  const int end = map[B::kNeck] >= 0 ? map[B::kNeck] : map[B::kHead];
  if (!chain.empty() && end >= 0 && src.present[size_t(D::kSpine)]) {
    BoneRule& s = plan.spine;
    s.joint = chain.back();
    s.driver = D::kSpine;
    s.aim_local = glm::normalize(to_local(rot[size_t(s.joint)], pos[size_t(end)] - pos[size_t(s.joint)]));
    s.correction = correction_rotation(map.rest_correction_deg[size_t(B::kUpperChest)]);
    if (map.twist[size_t(B::kUpperChest)] == TwistSource::kShoulders && map[B::kLeftUpperArm] >= 0) {
      s.secondary = D::kShoulderLine;
      s.twist = 1.0;
      s.twist_local = to_local(rot[size_t(s.joint)], pos[size_t(map[B::kLeftUpperArm])] - pos[size_t(map[B::kRightUpperArm])]);
    }
    for (size_t k = 0; k < chain.size(); ++k) {
      BoneRule r;
      r.rule = Rule::kSpine;
      r.joint = chain[k];
      r.chain_index = int(k);
      r.chain_size = int(chain.size());
      plan.by_joint[size_t(chain[k])] = r;
    }
  }
  if (usable(B::kHead) && src.present[size_t(D::kFaceForward)]) {
    BoneRule r;
    r.rule = Rule::kHead;
    r.joint = map[B::kHead];
    plan.by_joint[size_t(r.joint)] = r;
    if (usable(B::kNeck)) {
      r.rule = Rule::kNeck;
      r.joint = map[B::kNeck];
      plan.by_joint[size_t(r.joint)] = r;
    }
  }
  return plan;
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

  const Plan plan = make_plan(src, sk, map);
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
    // The character frame rides on the base pose's hips.
    const glm::dquat hips_delta = base_world[size_t(hips)] * glm::inverse(rest_rot[size_t(hips)]);
    const glm::dquat frame_q = hips_delta * glm::quat_cast(map.character_frame);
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
  layer_rotations(base, weights, out.rotations);
  make_continuous(out.rotations, out.frames, n);

  out.rotation_animated.assign(size_t(n), 0);
  out.translation_animated.assign(size_t(n), 0);
  for (int j = 0; j < n; ++j) out.rotation_animated[size_t(j)] = weights[size_t(j)] > 0 && plan.by_joint[size_t(j)].has_value();
  if (options.base_clip)
    for (const ClipChannel& c : options.base_clip->channels)
      (c.path == ClipChannel::Path::kRotation ? out.rotation_animated : out.translation_animated)[size_t(c.joint)] = 1;
  return out;
}

}  // namespace c2g2
