#include "retarget/pose_layering.h"

#include "core/error.h"

namespace c2g2 {

std::vector<double> mask_weights(const BoundRetargetMap& map, int joint_count, const std::string& mask, double weight) {
  const auto bones = mask_bones(mask);
  if (!bones) fail(ErrorCode::kInvalidArgument, "unknown mask '" + mask + "' (known: " + known_mask_names() + ")");
  if (!(weight >= 0.0 && weight <= 1.0)) fail(ErrorCode::kInvalidArgument, "blend weight must lie in [0, 1]");
  std::vector<double> out(size_t(joint_count), 0.0);
  for (HumanoidBone b : *bones)
    if (map[b] >= 0 && !map.ignored[size_t(b)]) out[size_t(map[b])] = weight;
  return out;
}

void base_pose(const CharacterSkeleton& skeleton, const GltfClip* clip, int64_t frames, double fps,
               std::vector<glm::dquat>& rotations, std::vector<glm::dvec3>& translations) {
  const size_t n = size_t(skeleton.joint_count());
  rotations.resize(size_t(frames) * n);
  translations.resize(size_t(frames) * n);
  std::vector<glm::dquat> r = skeleton.rest_rotations();
  std::vector<glm::dvec3> t;
  for (const CharacterJoint& j : skeleton.joints) t.push_back(j.translation);
  for (int64_t f = 0; f < frames; ++f) {
    std::vector<glm::dquat> fr = r;
    std::vector<glm::dvec3> ft = t;
    if (clip) sample_clip(*clip, double(f) / fps, fr, ft);
    std::copy(fr.begin(), fr.end(), rotations.begin() + std::ptrdiff_t(size_t(f) * n));
    std::copy(ft.begin(), ft.end(), translations.begin() + std::ptrdiff_t(size_t(f) * n));
  }
}

void layer_rotations(const std::vector<glm::dquat>& base, const std::vector<double>& weights,
                     std::vector<glm::dquat>& generated) {
  const size_t n = weights.size();
  for (size_t i = 0; i < generated.size(); ++i) {
    const double w = weights[i % n];
    generated[i] = w >= 1.0 ? generated[i] : w <= 0.0 ? base[i] : glm::normalize(glm::slerp(base[i], generated[i], w));
  }
}

void make_continuous(std::vector<glm::dquat>& rotations, int64_t frames, int joints,
                     const std::vector<glm::dquat>* before) {
  for (int64_t f = 0; f < frames; ++f)
    for (int j = 0; j < joints; ++j) {
      glm::dquat& q = rotations[size_t(f) * size_t(joints) + size_t(j)];
      q = glm::normalize(q);
      const glm::dquat ref = f > 0   ? rotations[size_t(f - 1) * size_t(joints) + size_t(j)]
                             : before ? (*before)[size_t(j)]
                                      : glm::dquat(1, 0, 0, 0);
      if (glm::dot(q, ref) < 0) q = -q;
    }
}

}  // namespace c2g2
