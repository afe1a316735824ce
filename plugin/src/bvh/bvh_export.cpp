#include "bvh/bvh_export.h"

#include <cctype>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include "core/error.h"
#include "motion/rotations.h"
#include "retarget/source_drivers.h"

namespace c2g2 {
namespace {

constexpr double kCentimetresPerMetre = 100.0;

struct BvhNode {
  std::string name;
  int parent = -1;
  glm::dvec3 offset{0.0};          // centimetres, in the parent's frame
  glm::dvec3 end_site{0.0};        // for leaves
  bool leaf = false;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return buf;
}

std::string vec(const glm::dvec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

std::string bvh_name(const std::string& name) {
  std::string out = name.empty() ? "joint" : name;
  for (char& c : out)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}') c = '_';
  return out;
}

// HIERARCHY of nodes stored parents first; rows are frames of channel values
// in node order (root: 3 positions + 3 rotations, others 3 rotations). The
// file lists joints depth first, and its frame lines follow that order.
std::string write_bvh(const std::vector<BvhNode>& nodes, const std::vector<std::vector<double>>& rows, double fps) {
  std::vector<std::vector<int>> children(nodes.size());
  for (size_t i = 1; i < nodes.size(); ++i) children[size_t(nodes[i].parent)].push_back(int(i));
  std::string out = "HIERARCHY\n";
  std::vector<int> file_order;
  std::function<void(int, int)> emit = [&](int n, int depth) {
    file_order.push_back(n);
    const std::string pad(size_t(depth) * 2, ' ');
    const BvhNode& node = nodes[size_t(n)];
    out += pad + (n == 0 ? "ROOT " : "JOINT ") + node.name + "\n" + pad + "{\n";
    out += pad + "  OFFSET " + vec(node.offset) + "\n";
    out += pad + (n == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                         : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    for (int c : children[size_t(n)]) emit(c, depth + 1);
    if (children[size_t(n)].empty())
      out += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET " + vec(node.end_site) + "\n" + pad + "  }\n";
    out += pad + "}\n";
  };
  emit(0, 0);
  out += "MOTION\nFrames: " + std::to_string(rows.size()) + "\nFrame Time: " + number(1.0 / fps) + "\n";
  for (const auto& row : rows) {
    for (int n : file_order) {
      const size_t first = n == 0 ? 0 : 6 + 3 * size_t(n - 1);
      for (size_t i = first; i < first + (n == 0 ? 6 : 3); ++i) out += (i ? " " : "") + number(row[i]);
    }
    out += "\n";
  }
  return out;
}

// Z, X, Y Euler degrees of a rotation (R = Rz · Rx · Ry), each taken within
// 180° of `previous` so the channels do not wrap.
glm::dvec3 euler_zxy(const glm::dquat& q, const glm::dvec3& previous) {
  double z, x, y;
  glm::extractEulerAngleZXY(glm::dmat4(glm::mat4_cast(q)), z, x, y);
  glm::dvec3 out = glm::degrees(glm::dvec3(z, x, y));
  for (int i = 0; i < 3; ++i) out[i] -= 360.0 * std::round((out[i] - previous[i]) / 360.0);
  return out;
}

void append_rotation(std::vector<double>& row, const glm::dquat& q, glm::dvec3& previous) {
  previous = euler_zxy(q, previous);
  row.insert(row.end(), {previous.x, previous.y, previous.z});
}

}  // namespace

std::string encode_ted_bvh(const Motion& m, double multiplier) {
  m.validate("motion");
  const SkeletonSpec& spec = m.spec();
  const size_t bones = spec.bones.size();
  const bool unit = m.representation == DirRepresentation::kUnit;
  // Mean length of each bone over the take, in centimetres.
  std::vector<double> length(bones, 0.0);
  for (int64_t f = 0; f < m.frames; ++f)
    for (size_t b = 0; b < bones; ++b) {
      const float* v = m.dirs.data() + (size_t(f) * bones + b) * 3;
      length[b] += glm::length(glm::dvec3(v[0], v[1], v[2])) * (unit ? spec.bones[b].length : multiplier);
    }
  std::vector<int> outgoing(size_t(spec.joint_count()), 0);
  for (const Bone& b : spec.bones) ++outgoing[size_t(b.parent)];
  std::vector<BvhNode> nodes;
  std::vector<glm::dvec3> rest(bones);
  std::vector<int> node_of_bone(bones), node_ending_at(size_t(spec.joint_count()), 0);
  nodes.push_back({spec.joint_names[0], -1, glm::dvec3(0.0), glm::dvec3(0.0), false});
  for (size_t b = 0; b < bones; ++b) {
    const Bone& bone = spec.bones[b];
    length[b] = length[b] / double(m.frames) * kCentimetresPerMetre;
    rest[b] = glm::normalize(ted_to_character_axes(m.skeleton, spec.mean_dir_vec.data() + b * 3));
    const std::string& p = spec.joint_names[size_t(bone.parent)];
    BvhNode node;
    node.name = outgoing[size_t(bone.parent)] == 1 && bone.parent != 0 ? p : p + "_to_" + spec.joint_names[size_t(bone.child)];
    node.parent = node_ending_at[size_t(bone.parent)];
    // The parent node sits at the start of its own bone; this one at its end.
    node.offset = node.parent == 0 ? glm::dvec3(0.0) : nodes[size_t(node.parent)].end_site;
    node.end_site = rest[b] * length[b];
    node_of_bone[b] = int(nodes.size());
    node_ending_at[size_t(bone.child)] = int(nodes.size());
    nodes.push_back(node);
  }
  // The offsets of a node's children are the end of its bone.
  std::vector<std::vector<double>> rows;
  std::vector<glm::dvec3> previous(nodes.size(), glm::dvec3(0.0));
  std::vector<glm::dquat> world(nodes.size());
  for (int64_t f = 0; f < m.frames; ++f) {
    std::vector<double> row = {0, 0, 0};
    world[0] = glm::dquat(1, 0, 0, 0);
    append_rotation(row, world[0], previous[0]);
    for (size_t b = 0; b < bones; ++b) {
      const size_t n = size_t(node_of_bone[b]);
      const glm::dquat parent = world[size_t(nodes[n].parent)];
      const glm::dvec3 d = ted_to_character_axes(m.skeleton, m.dirs.data() + (size_t(f) * bones + b) * 3);
      world[n] = glm::length(d) > 1e-12 ? glm::quat_cast(rotation_between(glm::normalize(parent * rest[b]), glm::normalize(d))) * parent : parent;
      append_rotation(row, glm::inverse(parent) * world[n], previous[n]);
    }
    rows.push_back(std::move(row));
  }
  return write_bvh(nodes, rows, m.fps);
}

std::string encode_character_bvh(const CharacterSkeleton& s, const RetargetResult& r, double metres_per_unit) {
  for (size_t j = 1; j < s.joints.size(); ++j)
    if (s.joints[j].parent < 0)
      fail(ErrorCode::kInvalidArgument, "BVH holds one hierarchy, but the skeleton has several roots ('" + s.joints[0].name +
                                            "', '" + s.joints[j].name + "')");
  const double cm = metres_per_unit * kCentimetresPerMetre;
  std::vector<BvhNode> nodes;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const CharacterJoint& joint = s.joints[j];
    BvhNode node;
    node.name = bvh_name(joint.name);
    node.parent = joint.parent;
    // Parents' uniform scales are baked into the offsets.
    node.offset = joint.parent < 0 ? glm::dvec3(0.0) : joint.translation * s.world_scale(joint.parent) * cm;
    nodes.push_back(node);
  }
  std::vector<std::vector<double>> rows;
  std::vector<glm::dvec3> previous(nodes.size(), glm::dvec3(0.0));
  for (int64_t f = 0; f < r.frames; ++f) {
    // The root carries its world placement: the node above it is baked in.
    const glm::dvec3 root = s.root_parent_translation + s.root_parent_rotation * (s.root_parent_scale * r.translation(f, 0));
    std::vector<double> row = {root.x * cm, root.y * cm, root.z * cm};
    append_rotation(row, s.root_parent_rotation * r.rotation(f, 0), previous[0]);
    for (size_t j = 1; j < nodes.size(); ++j) append_rotation(row, r.rotation(f, int(j)), previous[j]);
    rows.push_back(std::move(row));
  }
  return write_bvh(nodes, rows, r.fps);
}

}  // namespace c2g2
