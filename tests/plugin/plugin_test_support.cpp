#include "plugin_test_support.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "synthetic/corpus_generator.h"

namespace c2g2::test {
namespace {

using B = HumanoidBone;

struct Segment {
  B from, to;
  std::string ted_from, ted_to;
};

std::vector<Segment> segments() {
  std::vector<Segment> out = {{B::kUpperChest, B::kNeck, "spine", "neck"}};
  for (bool left : {true, false}) {
    const std::string s = left ? "left_" : "right_";
    auto b = [&](B l) { return left ? l : static_cast<B>(static_cast<int>(l) + 4); };
    out.push_back({b(B::kLeftShoulder), b(B::kLeftUpperArm), "neck", s + "shoulder"});
    out.push_back({b(B::kLeftUpperArm), b(B::kLeftLowerArm), s + "shoulder", s + "elbow"});
    out.push_back({b(B::kLeftLowerArm), b(B::kLeftHand), s + "elbow", s + "wrist"});
    const std::vector<HumanoidBone> f = finger_bones(left);
    out.push_back({b(B::kLeftHand), f[6], s + "wrist", s + "middle_1"});
    const char* fingers[5] = {"thumb", "index", "middle", "ring", "pinky"};
    for (size_t k = 0; k < 5; ++k) {
      const std::string base = s + fingers[k];
      out.push_back({f[3 * k], f[3 * k + 1], base + "_1", base + "_2"});
      out.push_back({f[3 * k + 1], f[3 * k + 2], base + "_2", base + "_3"});
    }
  }
  return out;
}

glm::dvec3 face_forward(const Motion& m, const std::vector<float>& joints, int64_t frame) {
  auto at = [&](const char* n) { return ted_joint(m, joints, frame, n); };
  return at("nose") - 0.5 * (at("left_ear") + at("right_ear"));
}

const SyntheticTake& synthetic_take() {
  static const SyntheticTake take = [] {
    CorpusOptions options;
    options.seed = 7;
    options.min_sentences = 2;
    options.max_sentences = 2;
    const std::vector<SyntheticSpeaker> speakers = make_synthetic_speakers(1, options.seed);
    return generate_take(options, speakers[0], 0);
  }();
  return take;
}

}  // namespace

const Motion& generated_take() { return synthetic_take().unit; }
const Motion& generated_take_real_length() { return synthetic_take().real; }

const std::vector<TestCharacter>& test_characters() {
  static const std::vector<TestCharacter> c = {
      {"mixamo_michelle", "Michelle.glb", "mixamo"},
      {"quaternius_superhero_male", "Superhero_Male_FullBody.gltf", "unreal_mannequin"},
      {"rpm_brunette", "brunette-t.glb", "ready_player_me"},
  };
  return c;
}

glm::dvec3 ted_joint(const Motion& m, const std::vector<float>& joints, int64_t frame, const std::string& name) {
  const SkeletonSpec& spec = m.spec();
  const float* p = joints.data() + (size_t(frame) * size_t(spec.joint_count()) + size_t(spec.joint_index(name))) * 3;
  return {p[0], -p[1], -p[2]};
}

double degrees_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 / M_PI;
}

double degrees_between(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))))));
}

std::vector<glm::dvec3> world_positions(const CharacterSkeleton& s, const RetargetResult& r, int64_t frame,
                                        std::vector<glm::dquat>* world_rotations) {
  std::vector<glm::dvec3> pos(s.joints.size());
  std::vector<glm::dquat> rot(s.joints.size());
  std::vector<double> scale(s.joints.size());
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const int p = s.joints[j].parent;
    const glm::dquat pr = p < 0 ? s.root_parent_rotation : rot[size_t(p)];
    const glm::dvec3 pp = p < 0 ? s.root_parent_translation : pos[size_t(p)];
    const double ps = p < 0 ? s.root_parent_scale : scale[size_t(p)];
    pos[j] = pp + pr * (ps * r.translation(frame, int(j)));
    rot[j] = pr * r.rotation(frame, int(j));
    scale[j] = ps * s.joints[j].scale;
  }
  if (world_rotations) *world_rotations = rot;
  return pos;
}

DirectionCheck check_directions(const Motion& motion, const CharacterSkeleton& s, const BoundRetargetMap& map,
                                const RetargetResult& result) {
  DirectionCheck out;
  const SkeletonSpec& spec = motion.spec();
  const std::vector<float> joints = motion.joint_positions();
  Motion mean_pose;
  mean_pose.skeleton = motion.skeleton;
  mean_pose.frames = 1;
  mean_pose.dirs = spec.mean_dir_vec;
  const std::vector<float> mean = mean_pose.joint_positions();
  const glm::dmat3 frame = map.character_frame;
  std::vector<glm::dquat> rest_rot, rot;
  std::vector<glm::dvec3> rest_pos;
  s.rest_pose(rest_rot, rest_pos);
  const std::vector<Segment> segs = segments();
  for (int64_t f = 0; f < motion.frames; ++f) {
    const std::vector<glm::dvec3> pos = world_positions(s, result, f, &rot);
    int count = 0;
    auto record = [&](double deg, const std::string& what) {
      ++count;
      if (deg > out.worst_degrees) {
        out.worst_degrees = deg;
        out.worst_what = what + " frame " + std::to_string(f);
      }
    };
    for (const Segment& seg : segs) {
      int from = map[seg.from], to = map[seg.to];
      const bool left = is_left_bone(seg.from);
      // A folded hand (no hand joint) has no turn of its own; its forearm
      // reaches from the elbow to the finger bases.
      if ((seg.from == B::kLeftHand || seg.from == B::kRightHand) && map.hand_folded(left)) continue;
      if (from >= 0 && from == to) to = map.folded_forearm_end(left);
      if (from < 0 || to < 0) continue;
      const glm::dvec3 expected = frame * (ted_joint(motion, joints, f, seg.ted_to) - ted_joint(motion, joints, f, seg.ted_from));
      const glm::dvec3 got = pos[size_t(to)] - pos[size_t(from)];
      record(degrees_between(expected, got), humanoid_bone_name(seg.from));
    }
    if (map[B::kHead] >= 0) {
      const int h = map[B::kHead];
      const glm::dquat turn = rot[size_t(h)] * glm::inverse(rest_rot[size_t(h)]);
      const glm::dvec3 got = turn * (frame * face_forward(mean_pose, mean, 0));
      record(degrees_between(frame * face_forward(motion, joints, f), got), "head");
    }
    out.segments = count;
  }
  return out;
}

}  // namespace c2g2::test
