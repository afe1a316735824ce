#include "retarget/body_capsules.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gltf/gltf_hierarchy.h"
#include "gltf/gltf_meshes.h"

namespace c2g2 {
namespace {

using B = HumanoidBone;

// Radii from the shoulder span (the distance between the upper arms' joints)
// where no mesh says better; human proportions.
constexpr double kTorsoPerSpan = 0.30, kHeadPerSpan = 0.25, kUpperArmPerSpan = 0.13, kForearmPerSpan = 0.10,
                 kHandPerSpan = 0.07;
// The head's height above its joint, per span, when no joint marks its top.
constexpr double kHeadHeightPerSpan = 0.6;
// Fewer vertices than this on a capsule's joint: too few to fit.
constexpr size_t kMinFitVertices = 24;

glm::dvec3 closest_on_segment(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& p) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 1e-18 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Closest points of segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection §5.1.9).
std::pair<glm::dvec3, glm::dvec3> closest_points(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& p2,
                                                 const glm::dvec3& q2) {
  const glm::dvec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-18 && e <= 1e-18) return {p1, p2};
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p1 + d1 * s, p2 + d2 * t};
}

// Rest-pose world positions of the skinned mesh's vertices, each with the
// skeleton joint that moves it most; empty when there is no skinned mesh.
std::vector<std::pair<glm::dvec3, int>> skinned_vertices(const GltfCharacter& ch) {
  std::vector<std::pair<glm::dvec3, int>> out;
  if (!ch.skinned) return out;
  GltfMeshes meshes;
  try {
    meshes = read_gltf_meshes(ch.document, read_gltf_hierarchy(ch.document, ch.label), ch.label);
  } catch (const std::exception&) {
    return out;  // a mesh the renderer cannot read: fit to the skeleton instead
  }
  const CharacterSkeleton& sk = ch.skeleton;
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
  sk.rest_pose(rot, pos);
  // Skin joint → skeleton joint, and its rest world matrix times its inverse bind matrix.
  std::vector<int> joint_of(meshes.skin.joint_nodes.size(), -1);
  std::vector<glm::dmat4> skinning(meshes.skin.joint_nodes.size(), glm::dmat4(1.0));
  for (size_t i = 0; i < meshes.skin.joint_nodes.size(); ++i) {
    for (int j = 0; j < sk.joint_count(); ++j)
      if (sk.joints[size_t(j)].node == meshes.skin.joint_nodes[i]) joint_of[i] = j;
    if (joint_of[i] < 0 || i >= meshes.skin.inverse_bind_matrices.size()) continue;
    const int j = joint_of[i];
    const glm::dmat4 world = glm::translate(glm::dmat4(1.0), pos[size_t(j)]) * glm::mat4_cast(rot[size_t(j)]) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(sk.world_scale(j)));
    skinning[i] = world * glm::dmat4(meshes.skin.inverse_bind_matrices[i]);
  }
  for (const GltfPrimitive& p : meshes.primitives) {
    if (!p.skinned) continue;
    for (const GltfVertex& v : p.vertices) {
      glm::dvec4 world(0.0);
      int dominant = -1;
      double most = 0.0;
      for (int k = 0; k < 4; ++k) {
        const size_t s = v.joints[size_t(k)];
        if (v.weights[k] <= 0.0f || s >= skinning.size()) continue;
        world += double(v.weights[k]) * (skinning[s] * glm::dvec4(glm::dvec3(v.position), 1.0));
        if (v.weights[k] > most) most = v.weights[k], dominant = joint_of[s];
      }
      if (dominant >= 0) out.push_back({glm::dvec3(world), dominant});
    }
  }
  return out;
}

}  // namespace

PlacedCapsule place(const Capsule& c, const std::vector<glm::dquat>& rot, const std::vector<glm::dvec3>& pos) {
  const glm::dquat& q = rot[size_t(c.joint)];
  const glm::dvec3& p = pos[size_t(c.joint)];
  return {p + q * c.a, p + q * c.b, c.radius};
}

Overlap overlap(const PlacedCapsule& mover, const PlacedCapsule& obstacle) {
  const auto [on_mover, on_obstacle] = closest_points(mover.a, mover.b, obstacle.a, obstacle.b);
  const glm::dvec3 gap = on_mover - on_obstacle;
  const double distance = glm::length(gap);
  Overlap o;
  o.depth = std::max(0.0, mover.radius + obstacle.radius - distance);
  o.push = distance > 1e-9 ? gap / distance : glm::dvec3(0.0);
  return o;
}

BodyCapsules fit_body_capsules(const GltfCharacter& ch, const BoundRetargetMap& map) {
  const CharacterSkeleton& sk = ch.skeleton;
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
  sk.rest_pose(rot, pos);
  BodyCapsules out;
  const int left_arm = map[B::kLeftUpperArm], right_arm = map[B::kRightUpperArm];
  if (left_arm < 0 || right_arm < 0) return out;  // no body to keep the hands out of
  const double span = glm::length(pos[size_t(left_arm)] - pos[size_t(right_arm)]);
  const glm::dvec3 up = map.character_frame[1];

  const std::vector<std::pair<glm::dvec3, int>> vertices = skinned_vertices(ch);
  auto make = [&](int joint, const glm::dvec3& a, const glm::dvec3& b, double fallback_radius) {
    Capsule c;
    c.joint = joint;
    c.a = glm::inverse(rot[size_t(joint)]) * (a - pos[size_t(joint)]);
    c.b = glm::inverse(rot[size_t(joint)]) * (b - pos[size_t(joint)]);
    c.radius = fallback_radius;
    std::vector<double> distances;
    for (const auto& [v, j] : vertices)
      if (j == joint) distances.push_back(glm::length(v - closest_on_segment(a, b, v)));
    if (distances.size() >= kMinFitVertices) {
      std::nth_element(distances.begin(), distances.begin() + std::ptrdiff_t(distances.size() / 2), distances.end());
      c.radius = distances[distances.size() / 2];
      out.from_mesh = true;
    }
    return c;
  };

  std::vector<int> chain;
  for (B b : {B::kHips, B::kSpine, B::kChest, B::kUpperChest, B::kNeck})
    if (map[b] >= 0) chain.push_back(map[b]);
  for (size_t i = 0; i + 1 < chain.size(); ++i)
    out.torso.push_back(make(chain[i], pos[size_t(chain[i])], pos[size_t(chain[i + 1])], kTorsoPerSpan * span));

  if (const int head = map[B::kHead]; head >= 0) {
    glm::dvec3 top = pos[size_t(head)] + kHeadHeightPerSpan * span * up;
    for (int j = 0; j < sk.joint_count(); ++j)  // a head-top joint (headEnd, HeadTop_End) marks it better
      if (sk.joints[size_t(j)].parent == head && glm::dot(pos[size_t(j)] - pos[size_t(head)], up) > 0.2 * span)
        top = pos[size_t(j)];
    out.head = make(head, pos[size_t(head)], top, kHeadPerSpan * span);
  }

  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const int upper = map[left ? B::kLeftUpperArm : B::kRightUpperArm];
    const int lower = map[left ? B::kLeftLowerArm : B::kRightLowerArm];
    const int hand = map[left ? B::kLeftHand : B::kRightHand];
    const int middle_tip = map[left ? B::kLeftMiddleDistal : B::kRightMiddleDistal];
    ArmCapsules& arm = out.arms[side];
    if (upper < 0 || lower < 0) continue;
    arm.upper = make(upper, pos[size_t(upper)], pos[size_t(lower)], kUpperArmPerSpan * span);
    // A folded hand (no hand joint): the forearm reaches to the fingers' roots.
    const int wrist = hand >= 0 ? hand : map.folded_forearm_end(left);
    if (wrist < 0) continue;
    arm.forearm = make(lower, pos[size_t(lower)], pos[size_t(wrist)], kForearmPerSpan * span);
    const glm::dvec3 along = pos[size_t(wrist)] - pos[size_t(lower)];
    const glm::dvec3 tip = middle_tip >= 0 ? pos[size_t(middle_tip)] : pos[size_t(wrist)] + 0.45 * along;
    arm.hand = make(hand >= 0 ? hand : lower, pos[size_t(wrist)], tip, kHandPerSpan * span);
  }
  return out;
}

}  // namespace c2g2
