#include "retarget/retarget_plan.h"

#include <glm/geometric.hpp>

namespace c2g2 {
namespace {

using B = HumanoidBone;
using D = Driver;
using Rule = BoneRule::Kind;

// Twist weight of each source: how much of the measured twist is applied.
double twist_weight(TwistSource s) {
  switch (s) {
    case TwistSource::kRest: return 0.0;
    case TwistSource::kHalfPalm: return 0.5;
    default: return 1.0;
  }
}

glm::dquat correction_rotation(const glm::dvec3& deg) {
  const glm::dvec3 r = glm::radians(deg);
  return glm::angleAxis(r.z, glm::dvec3(0, 0, 1)) * glm::angleAxis(r.y, glm::dvec3(0, 1, 0)) *
         glm::angleAxis(r.x, glm::dvec3(1, 0, 0));
}

glm::dvec3 to_local(const glm::dquat& world_rotation, const glm::dvec3& v) { return glm::inverse(world_rotation) * v; }

}  // namespace

RetargetPlan make_retarget_plan(const std::array<bool, kDriverCount>& present, const CharacterSkeleton& sk,
                                const BoundRetargetMap& map) {
  RetargetPlan plan;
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
    if (!usable(bone) || !present[size_t(driver)]) return;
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
    } else if ((ts == TwistSource::kPalm || ts == TwistSource::kHalfPalm) && present[size_t(palm)] && map[index] >= 0 &&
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
  if (!chain.empty() && end >= 0 && present[size_t(D::kSpine)]) {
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
  if (usable(B::kHead) && present[size_t(D::kFaceForward)]) {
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

glm::dquat character_frame_at(const BoundRetargetMap& map, const glm::dquat& rest_hips, const glm::dquat& posed_hips) {
  return posed_hips * glm::inverse(rest_hips) * glm::quat_cast(map.character_frame);
}

glm::dmat3 face_frame(const glm::dvec3& forward, const glm::dvec3& lateral) {
  const glm::dvec3 f = glm::normalize(forward);
  glm::dvec3 l = lateral - glm::dot(lateral, f) * f;
  l = glm::length(l) > 1e-9 ? glm::normalize(l) : glm::normalize(glm::cross(glm::dvec3(0, 1, 0), f));
  return glm::dmat3(l, glm::cross(f, l), f);
}


}  // namespace c2g2
