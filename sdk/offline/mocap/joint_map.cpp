#include "mocap/joint_map.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <set>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "motion/rotations.h"
#include "motion/skeleton.h"

namespace c2g2 {
namespace {

using json = nlohmann::json;

const SkeletonSpec& ted() { return skeleton_spec(SkeletonKind::kTedExpressive); }

struct Unit {
  const char* name;
  double metres;
};
constexpr Unit kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};

class Reader {
 public:
  explicit Reader(const std::string& label) : label_(label) {}

  [[noreturn]] void bad(const std::string& where, const std::string& why) const {
    fail(ErrorCode::kParse, label_ + ": " + where + ": " + why);
  }

  const json& field(const json& obj, const std::string& where, const char* key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) bad(where, std::string("missing '") + key + "'");
    return *it;
  }

  std::string string(const json& v, const std::string& where) const {
    if (!v.is_string() || v.get_ref<const std::string&>().empty()) bad(where, "expected a non-empty string");
    return v.get<std::string>();
  }

  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) bad(where, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) bad(where, "not a finite number");
    return d;
  }

  void only_keys(const json& obj, const std::string& where, std::initializer_list<const char*> keys) const {
    if (!obj.is_object()) bad(where, "expected an object");
    for (const auto& item : obj.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (!known) bad(where, "unknown key '" + item.key() + "'");
    }
  }

  glm::dvec3 axis(const json& v, const std::string& where) const {
    const std::string s = string(v, where);
    if (s.size() != 2 || (s[0] != '+' && s[0] != '-') || s[1] < 'x' || s[1] > 'z')
      bad(where, "'" + s + "' is not one of +x, -x, +y, -y, +z, -z");
    glm::dvec3 a(0.0);
    a[s[1] - 'x'] = s[0] == '+' ? 1.0 : -1.0;
    return a;
  }

  JointRule rule(const json& v, const std::string& where) const {
    JointRule r;
    if (v.is_string()) {
      r.terms.push_back({string(v, where), 1.0});
      return r;
    }
    only_keys(v, where, {"joint", "blend", "along", "attached", "fallback", "comment"});
    const int kinds = static_cast<int>(v.count("joint") + v.count("blend") + v.count("along") + v.count("attached") +
                                       v.count("fallback"));
    if (kinds != 1) bad(where, "needs exactly one of 'joint', 'blend', 'along', 'attached', 'fallback'");
    if (v.count("comment")) string(v["comment"], where + ".comment");
    if (v.count("joint")) {
      r.terms.push_back({string(v["joint"], where + ".joint"), 1.0});
    } else if (v.count("blend")) {
      const json& list = v["blend"];
      if (!list.is_array() || list.empty()) bad(where + ".blend", "expected a non-empty array");
      double sum = 0;
      for (size_t i = 0; i < list.size(); ++i) {
        const std::string at = where + ".blend[" + std::to_string(i) + "]";
        only_keys(list[i], at, {"joint", "weight"});
        r.terms.push_back({string(field(list[i], at, "joint"), at + ".joint"),
                           number(field(list[i], at, "weight"), at + ".weight")});
        sum += r.terms.back().weight;
      }
      // Weights are positions' coefficients: anything but 1 would scale the
      // point towards the origin of the source's coordinates.
      if (std::abs(sum - 1.0) > 1e-6) bad(where + ".blend", "weights sum to " + std::to_string(sum) + ", not 1");
    } else if (v.count("along")) {
      const json& a = v["along"];
      only_keys(a, where + ".along", {"from", "to", "t"});
      const double t = number(field(a, where + ".along", "t"), where + ".along.t");
      r.terms.push_back({string(field(a, where + ".along", "from"), where + ".along.from"), 1.0 - t});
      r.terms.push_back({string(field(a, where + ".along", "to"), where + ".along.to"), t});
    } else if (v.count("attached")) {
      const json& a = v["attached"];
      only_keys(a, where + ".attached", {"joint", "offset"});
      r.kind = JointRule::Kind::kAttached;
      r.terms.push_back({string(field(a, where + ".attached", "joint"), where + ".attached.joint"), 1.0});
      const json& o = field(a, where + ".attached", "offset");
      if (!o.is_array() || o.size() != 3) bad(where + ".attached.offset", "expected [x, y, z]");
      for (int k = 0; k < 3; ++k) r.offset[k] = number(o[k], where + ".attached.offset");
    } else {
      if (string(v["fallback"], where + ".fallback") != "mean_hand")
        bad(where + ".fallback", "the only fallback is 'mean_hand'");
      r.kind = JointRule::Kind::kMeanHand;
    }
    return r;
  }

 private:
  const std::string& label_;
};

int parent_joint(int joint) {
  for (const Bone& b : ted().bones)
    if (b.child == joint) return b.parent;
  return -1;
}

// The wrist a finger joint hangs from, or -1 for joints outside the hands.
int wrist_of(int joint) {
  const int left = ted().joint_index("left_wrist"), right = ted().joint_index("right_wrist");
  for (int j = parent_joint(joint); j >= 0; j = parent_joint(j))
    if (j == left || j == right) return j;
  return -1;
}

int bone_to(int child) {
  for (int b = 0; b < ted().bone_count(); ++b)
    if (ted().bones[static_cast<size_t>(b)].child == child) return b;
  return -1;
}

glm::dvec3 mean_direction(int bone) {
  const float* v = ted().mean_dir_vec.data() + 3 * bone;
  return glm::normalize(glm::dvec3(v[0], v[1], v[2]));
}

}  // namespace

glm::dvec3 JointMap::to_ted(const glm::dvec3& source) const {
  const AxisConvention& axes = ted().axes;
  const double x = glm::dot(source, left), y = glm::dot(source, up), z = glm::dot(source, forward);
  return metres_per_unit * glm::dvec3(std::string(axes.x) == "left" ? x : -x,
                                      std::string(axes.y) == "down" ? -y : y,
                                      std::string(axes.z) == "back" ? -z : z);
}

std::vector<std::string> JointMap::approximated_joints() const {
  std::vector<std::string> out;
  for (size_t j = 0; j < rules.size(); ++j)
    if (rules[j].kind == JointRule::Kind::kMeanHand) out.push_back(ted().joint_names[j]);
  return out;
}

JointMap parse_joint_map(const json& doc, const std::string& label) {
  const Reader r(label);
  r.only_keys(doc, "map", {"format", "format_version", "name", "description", "target", "source", "joints"});
  if (r.field(doc, "map", "format") != "c2g2-joint-map") r.bad("format", "expected \"c2g2-joint-map\"");
  if (r.field(doc, "map", "format_version") != 1) r.bad("format_version", "only version 1 is known");
  if (r.field(doc, "map", "target") != ted().name) r.bad("target", "the only target is \"" + ted().name + "\"");
  JointMap map;
  map.name = r.string(r.field(doc, "map", "name"), "name");
  if (doc.count("description")) map.description = r.string(doc["description"], "description");

  const json& source = r.field(doc, "map", "source");
  r.only_keys(source, "source", {"units", "up", "forward", "handedness"});
  const std::string units = r.string(r.field(source, "source", "units"), "source.units");
  map.metres_per_unit = 0;
  for (const Unit& u : kUnits)
    if (units == u.name) map.metres_per_unit = u.metres;
  if (map.metres_per_unit == 0) r.bad("source.units", "'" + units + "' is not one of m, cm, mm, in");
  map.up = r.axis(r.field(source, "source", "up"), "source.up");
  map.forward = r.axis(r.field(source, "source", "forward"), "source.forward");
  if (glm::dot(map.up, map.forward) != 0) r.bad("source.forward", "must be perpendicular to source.up");
  const std::string hand = r.string(r.field(source, "source", "handedness"), "source.handedness");
  if (hand != "right" && hand != "left") r.bad("source.handedness", "expected \"right\" or \"left\"");
  // In a right-handed frame up × forward points to the character's left.
  map.left = hand == "right" ? glm::cross(map.up, map.forward) : glm::cross(map.forward, map.up);

  const json& joints = r.field(doc, "map", "joints");
  if (!joints.is_object()) r.bad("joints", "expected an object keyed by TED Expressive joint name");
  const std::set<std::string> ted_names(ted().joint_names.begin(), ted().joint_names.end());
  for (const auto& item : joints.items())
    if (!ted_names.count(item.key())) r.bad("joints", "'" + item.key() + "' is not a TED Expressive joint");
  for (int j = 0; j < ted().joint_count(); ++j) {
    const std::string& name = ted().joint_names[static_cast<size_t>(j)];
    if (!joints.count(name)) r.bad("joints", "no rule for TED joint '" + name + "'");
    map.rules.push_back(r.rule(joints[name], "joints." + name));
    if (map.rules.back().kind == JointRule::Kind::kMeanHand && wrist_of(j) < 0)
      r.bad("joints." + name, "'mean_hand' applies only to finger joints");
  }
  return map;
}

JointMap read_joint_map(const std::string& path) {
  return parse_joint_map(parse_json_document(read_file(path, JointMap::kMaxFileBytes), path), path);
}

BoundJointMap::BoundJointMap(const JointMap& map, const SourceSkeleton& skeleton) : map_(map) {
  if (map.rules.size() != static_cast<size_t>(ted().joint_count()))
    fail(ErrorCode::kInvalidArgument, "joint map '" + map.name + "' has " + std::to_string(map.rules.size()) +
                                          " rules, expected one per TED Expressive joint");
  for (size_t j = 0; j < map.rules.size(); ++j) {
    const JointRule& rule = map.rules[j];
    Rule bound{rule.kind, {}, rule.offset};
    for (const JointRule::Term& term : rule.terms) {
      const auto index = skeleton.find(term.joint);
      if (!index) {
        std::string names;
        for (const auto& n : skeleton.joint_names) names += (names.empty() ? "" : ", ") + n;
        fail(ErrorCode::kInvalidArgument, "joint map '" + map.name + "': TED joint '" + ted().joint_names[j] +
                                              "' needs source joint '" + term.joint +
                                              "', which this skeleton lacks (it has: " + names + ")");
      }
      bound.terms.push_back({*index, term.weight});
    }
    rules_.push_back(bound);
    if (rule.kind != JointRule::Kind::kMeanHand) continue;
    const int wrist = wrist_of(static_cast<int>(j));
    MeanHand* hand = nullptr;
    for (MeanHand& h : mean_hands_)
      if (h.wrist == wrist) hand = &h;
    if (!hand) {
      mean_hands_.push_back({parent_joint(wrist), wrist, bone_to(wrist), {}});
      hand = &mean_hands_.back();
    }
    hand->bones.push_back(bone_to(static_cast<int>(j)));
  }
  // Table order places every parent before its children.
  for (MeanHand& h : mean_hands_) std::sort(h.bones.begin(), h.bones.end());
}

void BoundJointMap::apply(const SourcePose& pose, float* ted_joints) const {
  std::vector<glm::dvec3> out(rules_.size(), glm::dvec3(0.0));
  for (size_t j = 0; j < rules_.size(); ++j) {
    const Rule& rule = rules_[j];
    if (rule.kind == JointRule::Kind::kMeanHand) continue;
    glm::dvec3 p(0.0);
    for (const Term& t : rule.terms) p += t.weight * pose.positions[static_cast<size_t>(t.joint)];
    if (rule.kind == JointRule::Kind::kAttached) p += pose.rotations[static_cast<size_t>(rule.terms[0].joint)] * rule.offset;
    out[j] = map_.to_ted(p);
  }
  for (const MeanHand& hand : mean_hands_) {
    const glm::dvec3 forearm = out[static_cast<size_t>(hand.wrist)] - out[static_cast<size_t>(hand.elbow)];
    const double length = glm::length(forearm);
    const double ted_length = ted().bones[static_cast<size_t>(hand.forearm_bone)].length;
    // A collapsed forearm has no direction; keep the mean hand as it is.
    const bool usable = length > 1e-9;
    const glm::dmat3 turn = usable ? rotation_between(mean_direction(hand.forearm_bone), forearm / length) : glm::dmat3(1.0);
    const double scale = usable ? length / ted_length : 1.0;
    for (int b : hand.bones) {
      const Bone& bone = ted().bones[static_cast<size_t>(b)];
      out[static_cast<size_t>(bone.child)] =
          out[static_cast<size_t>(bone.parent)] + scale * bone.length * (turn * mean_direction(b));
    }
  }
  for (size_t j = 0; j < out.size(); ++j)
    for (int k = 0; k < 3; ++k) ted_joints[3 * j + k] = static_cast<float>(out[j][k]);
}

}  // namespace c2g2
