#include "retarget/source_drivers.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "core/error.h"
#include "core/limits.h"
#include "motion/bone_vector_check.h"

namespace c2g2 {
namespace {

using D = Driver;

// Canonical-frame positions of one frame's joints.
using Joints = std::vector<glm::dvec3>;

Joints canonical_joints(const Motion& m, const std::vector<float>& positions, int64_t frame) {
  const int n = m.spec().joint_count();
  Joints out(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j)
    out[size_t(j)] = ted_to_character_axes(m.skeleton, positions.data() + (size_t(frame) * size_t(n) + size_t(j)) * 3);
  return out;
}

struct Extractor {
  const SkeletonSpec& spec;
  std::array<bool, kDriverCount>& present;
  SourceDrivers::Frame& out;
  const Joints& p;

  glm::dvec3 at(const char* joint) const { return p[size_t(spec.joint_index(joint))]; }
  void set(D d, const glm::dvec3& v) {
    out[size_t(d)] = v;
    present[size_t(d)] = true;
  }
};

// The bone drivers as joint indices, looked up once per motion.
struct BoneDriverJoints {
  D driver;
  int from, to;
};

std::vector<BoneDriverJoints> bone_driver_joints(const SkeletonSpec& spec) {
  std::vector<BoneDriverJoints> out;
  for (const BoneDriver& b : bone_drivers(spec.kind))
    out.push_back({b.driver, spec.joint_index(b.from), spec.joint_index(b.to)});
  return out;
}

void extract(const Motion& m, const std::vector<BoneDriverJoints>& bones, const Joints& p, SourceDrivers::Frame& out,
             std::array<bool, kDriverCount>& present) {
  Extractor e{m.spec(), present, out, p};
  for (const BoneDriverJoints& b : bones) e.set(b.driver, p[size_t(b.to)] - p[size_t(b.from)]);
  e.set(D::kShoulderLine, e.at("left_shoulder") - e.at("right_shoulder"));
  if (m.skeleton == SkeletonKind::kTedExpressive) {
    e.set(D::kFaceForward, e.at("nose") - 0.5 * (e.at("left_ear") + e.at("right_ear")));
    e.set(D::kFaceLateral, e.at("left_eye") - e.at("right_eye") + e.at("left_ear") - e.at("right_ear"));
    e.set(D::kLeftPalm, e.at("left_index_1") - e.at("left_pinky_1"));
    e.set(D::kRightPalm, e.at("right_index_1") - e.at("right_pinky_1"));
  } else {
    const glm::dvec3 up = e.at("head_top") - e.at("nose");
    const glm::dvec3 lateral = glm::cross(up, e.at("nose") - e.at("neck"));
    e.set(D::kFaceLateral, lateral);
    e.set(D::kFaceForward, glm::cross(lateral, up));
  }
}

// One frame's wrists from their shoulders in shoulder widths, and its arm
// length per shoulder width; nullopt where the shoulders coincide.
struct ArmFrame {
  std::array<glm::dvec3, 2> wrists;
  double arm_per_width = 0.0;
};

std::optional<ArmFrame> arm_frame(const SkeletonSpec& spec, const Joints& p, const SourceDrivers::Frame& mean) {
  auto at = [&](const std::string& joint) { return p[size_t(spec.joint_index(joint))]; };
  const glm::dvec3 neck = at("neck");
  const double width = glm::length(glm::length(at("left_shoulder") - neck) * mean[size_t(D::kLeftClavicle)] -
                                   glm::length(at("right_shoulder") - neck) * mean[size_t(D::kRightClavicle)]);
  if (!(width > 1e-9) || !std::isfinite(width)) return std::nullopt;
  ArmFrame out;
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "left_" : "right_";
    const glm::dvec3 shoulder = at(s + "shoulder"), elbow = at(s + "elbow"), wrist = at(s + "wrist");
    out.wrists[size_t(side)] = (wrist - shoulder) / width;
    out.arm_per_width += 0.5 * (glm::length(elbow - shoulder) + glm::length(wrist - elbow)) / width;
  }
  return out;
}

Motion mean_pose_motion(const Motion& like) {
  Motion m;
  m.skeleton = like.skeleton;
  m.representation = DirRepresentation::kUnit;
  m.frames = 1;
  m.dirs = like.spec().mean_dir_vec;
  return m;
}

}  // namespace

std::vector<BoneDriver> bone_drivers(SkeletonKind skeleton) {
  std::vector<BoneDriver> out{{D::kSpine, "spine", "neck"}};
  for (bool left : {true, false}) {
    const std::string s = left ? "left_" : "right_";
    auto d = [&](D l) { return left ? l : right_of(l); };
    out.push_back({d(D::kLeftClavicle), "neck", s + "shoulder"});
    out.push_back({d(D::kLeftUpperArm), s + "shoulder", s + "elbow"});
    out.push_back({d(D::kLeftForearm), s + "elbow", s + "wrist"});
    if (skeleton != SkeletonKind::kTedExpressive) continue;
    out.push_back({d(D::kLeftHand), s + "wrist", s + "middle_1"});
    const char* fingers[5] = {"thumb", "index", "middle", "ring", "pinky"};
    for (int f = 0; f < 5; ++f) {
      const std::string base = s + fingers[f];
      const D first = static_cast<D>(static_cast<int>(d(D::kLeftThumb1)) + 2 * f);
      out.push_back({first, base + "_1", base + "_2"});
      out.push_back({static_cast<D>(static_cast<int>(first) + 1), base + "_2", base + "_3"});
    }
  }
  return out;
}

glm::dvec3 ted_to_character_axes(SkeletonKind skeleton, const float* v) {
  return skeleton == SkeletonKind::kTedExpressive ? glm::dvec3(v[0], -v[1], -v[2]) : glm::dvec3(-v[0], -v[1], v[2]);
}

void check_retargetable(const Motion& motion, const std::string& label) {
  motion.validate(label);
  if (const auto problem = bone_vector_problem(motion.dirs.data(), motion.dirs.size(),
                                               static_cast<size_t>(motion.spec().bone_count()), {0.0, kMaxBoneLength}))
    fail(ErrorCode::kInvalidArgument, label + ": " + *problem + "; such a motion cannot be retargeted");
}

SourceDrivers source_drivers(const Motion& motion) {
  SourceDrivers out;
  out.frames = motion.frames;
  out.fps = motion.fps;
  const Motion mean = mean_pose_motion(motion);
  const std::vector<BoneDriverJoints> bones = bone_driver_joints(motion.spec());
  std::array<bool, kDriverCount> mean_present{};
  const Joints mean_joints = canonical_joints(mean, mean.joint_positions(), 0);
  extract(mean, bones, mean_joints, out.mean_pose, mean_present);
  for (glm::dvec3& v : out.mean_pose) v = glm::length(v) > 1e-12 ? glm::normalize(v) : glm::dvec3(0, 1, 0);
  const std::optional<ArmFrame> mean_arms = arm_frame(motion.spec(), mean_joints, out.mean_pose);

  const std::vector<float> positions = motion.joint_positions();
  out.values.resize(size_t(motion.frames));
  out.wrists.resize(size_t(motion.frames));
  int64_t measured = 0;
  for (int64_t f = 0; f < motion.frames; ++f) {
    SourceDrivers::Frame& frame = out.values[size_t(f)];
    const Joints joints = canonical_joints(motion, positions, f);
    extract(motion, bones, joints, frame, out.present);
    // Shoulders that coincide keep the previous frame's wrists (the mean pose's at frame 0).
    if (const std::optional<ArmFrame> arms = arm_frame(motion.spec(), joints, out.mean_pose)) {
      out.wrists[size_t(f)] = arms->wrists;
      out.arm_per_shoulder_width += arms->arm_per_width;
      ++measured;
    } else {
      out.wrists[size_t(f)] = f > 0 ? out.wrists[size_t(f - 1)] : mean_arms->wrists;
    }
    const SourceDrivers::Frame& previous = f > 0 ? out.values[size_t(f - 1)] : out.mean_pose;
    for (int d = 0; d < kDriverCount; ++d) {
      const double len = glm::length(frame[size_t(d)]);
      frame[size_t(d)] = len > 1e-9 && std::isfinite(len) ? frame[size_t(d)] / len : previous[size_t(d)];
    }
  }
  out.arm_per_shoulder_width = measured ? out.arm_per_shoulder_width / double(measured) : mean_arms->arm_per_width;
  return out;
}

}  // namespace c2g2
