// Joint maps: how the 43 TED Expressive joints are found in a source
// skeleton (BVH or SMPL-X), and how the source's units and axes become
// TED's (metres; +x character's left, +y down, +z back; see skeleton.h).
// File format: docs/mocap_import.md, schema assets_schema/joint_map.schema.json,
// presets in assets_schema/joint_maps/.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mocap/source_pose.h"

namespace c2g2 {

// How one TED joint is obtained from a source pose.
struct JointRule {
  enum class Kind {
    kBlend,     // Σ weight · position; one source with weight 1 is a plain
                // joint, negative weights extrapolate along a bone
    kAttached,  // a point fixed in a source joint's local frame: p + R · offset
    kMeanHand,  // a finger the source lacks: placed from its parent along
                // TED's mean bone direction (mean_dir_vec) turned by the
                // smallest rotation taking the mean forearm direction onto
                // this frame's elbow→wrist, with the TED bone length scaled
                // by this forearm's length over TED's. Forearm twist and
                // wrist bend are unknown, so the hand keeps the mean pose's
                // relation to the forearm.
  };
  struct Term {
    std::string joint;
    double weight;
  };
  Kind kind = Kind::kBlend;
  std::vector<Term> terms;       // kBlend: weights sum to 1; kAttached: one term
  glm::dvec3 offset{0.0};        // kAttached, source units, the joint's rest axes
};

struct JointMap {
  static constexpr uint64_t kMaxFileBytes = uint64_t(1) << 20;

  std::string name;
  std::string description;
  double metres_per_unit = 1.0;
  // Source-axis directions of the character's up, forward and left (unit).
  glm::dvec3 up{0, 1, 0}, forward{0, 0, 1}, left{1, 0, 0};
  std::vector<JointRule> rules;  // one per TED Expressive joint, in its order

  // Source coordinates → TED Expressive metres and axes.
  glm::dvec3 to_ted(const glm::dvec3& source) const;
  // TED joints placed by kMeanHand, by name.
  std::vector<std::string> approximated_joints() const;
};

// Throws kParse "<label>: <where>: <problem>" for anything the schema would
// reject and for what it cannot express (a zero-length axis, up parallel to
// forward, blend weights that do not sum to 1, a mean_hand rule on a joint
// that is not a finger).
JointMap parse_joint_map(const nlohmann::json& doc, const std::string& label);
JointMap read_joint_map(const std::string& path);

// A map bound to one source skeleton: joint names resolved to indices.
// Throws kInvalidArgument naming the map, the TED joint and the missing
// source joint, with the source's joint names listed.
class BoundJointMap {
 public:
  BoundJointMap(const JointMap& map, const SourceSkeleton& skeleton);
  // The 43 TED joints of one source pose, TED metres and axes: 43 × 3 floats.
  void apply(const SourcePose& pose, float* ted_joints) const;

 private:
  struct Term {
    int joint;
    double weight;
  };
  struct Rule {
    JointRule::Kind kind;
    std::vector<Term> terms;
    glm::dvec3 offset;
  };
  // One wrist whose fingers fall back to the mean hand.
  struct MeanHand {
    int elbow, wrist, forearm_bone;
    std::vector<int> bones;  // TED bones whose child is a kMeanHand joint, table order
  };
  JointMap map_;
  std::vector<Rule> rules_;
  std::vector<MeanHand> mean_hands_;
};

}  // namespace c2g2
