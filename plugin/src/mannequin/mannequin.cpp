#include "mannequin/mannequin.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

enum class Side { kCentre, kLeft, kRight };

struct JointDef {
  const char* name;
  const char* parent;   // nullptr for the root
  glm::dvec3 offset;    // from the parent, left side (x mirrored for the right)
  glm::dvec3 radii;     // ellipsoid of the bone to its first child: along, vertical-ish, across; 0 for none
};

// The left half and the centre; right-side joints mirror the left ones.
const std::vector<JointDef>& joint_defs() {
  static const std::vector<JointDef> defs = {
      {"hips", nullptr, {0, 0.98, 0}, {0.09, 0.15, 0.10}},
      {"spine", "hips", {0, 0.10, 0}, {0.08, 0.13, 0.09}},
      {"chest", "spine", {0, 0.12, 0}, {0.08, 0.15, 0.10}},
      {"upperChest", "chest", {0, 0.13, 0}, {0.09, 0.17, 0.10}},
      {"neck", "upperChest", {0, 0.13, 0}, {0.07, 0.045, 0.045}},
      {"head", "neck", {0, 0.09, 0}, {0.12, 0.085, 0.10}},
      {"headEnd", "head", {0, 0.21, 0}, {0, 0, 0}},
      {"leftShoulder", "upperChest", {0.03, 0.09, 0}, {0.08, 0.045, 0.045}},
      {"leftUpperArm", "leftShoulder", {0.13, 0, 0}, {0.16, 0.048, 0.048}},
      {"leftLowerArm", "leftUpperArm", {0.28, 0, 0}, {0.14, 0.04, 0.04}},
      {"leftHand", "leftLowerArm", {0.25, 0, 0}, {0.055, 0.018, 0.045}},
      {"leftThumbMetacarpal", "leftHand", {0.02, -0.01, 0.025}, {0.024, 0.012, 0.012}},
      {"leftThumbProximal", "leftThumbMetacarpal", {0.033, 0, 0.025}, {0.018, 0.01, 0.01}},
      {"leftThumbDistal", "leftThumbProximal", {0.028, 0, 0.014}, {0.015, 0.009, 0.009}},
      {"leftThumbTip", "leftThumbDistal", {0.024, 0, 0.008}, {0, 0, 0}},
      {"leftIndexProximal", "leftHand", {0.09, 0, 0.028}, {0.024, 0.009, 0.009}},
      {"leftIndexIntermediate", "leftIndexProximal", {0.045, 0, 0}, {0.015, 0.008, 0.008}},
      {"leftIndexDistal", "leftIndexIntermediate", {0.027, 0, 0}, {0.012, 0.007, 0.007}},
      {"leftIndexTip", "leftIndexDistal", {0.022, 0, 0}, {0, 0, 0}},
      {"leftMiddleProximal", "leftHand", {0.095, 0, 0.009}, {0.026, 0.009, 0.009}},
      {"leftMiddleIntermediate", "leftMiddleProximal", {0.049, 0, 0}, {0.016, 0.008, 0.008}},
      {"leftMiddleDistal", "leftMiddleIntermediate", {0.03, 0, 0}, {0.013, 0.007, 0.007}},
      {"leftMiddleTip", "leftMiddleDistal", {0.024, 0, 0}, {0, 0, 0}},
      {"leftRingProximal", "leftHand", {0.09, 0, -0.01}, {0.024, 0.009, 0.009}},
      {"leftRingIntermediate", "leftRingProximal", {0.045, 0, 0}, {0.015, 0.008, 0.008}},
      {"leftRingDistal", "leftRingIntermediate", {0.028, 0, 0}, {0.012, 0.007, 0.007}},
      {"leftRingTip", "leftRingDistal", {0.022, 0, 0}, {0, 0, 0}},
      {"leftLittleProximal", "leftHand", {0.082, 0, -0.028}, {0.02, 0.008, 0.008}},
      {"leftLittleIntermediate", "leftLittleProximal", {0.035, 0, 0}, {0.012, 0.007, 0.007}},
      {"leftLittleDistal", "leftLittleIntermediate", {0.022, 0, 0}, {0.01, 0.006, 0.006}},
      {"leftLittleTip", "leftLittleDistal", {0.019, 0, 0}, {0, 0, 0}},
      {"leftUpperLeg", "hips", {0.09, -0.06, 0}, {0.22, 0.07, 0.07}},
      {"leftLowerLeg", "leftUpperLeg", {0, -0.43, 0}, {0.22, 0.055, 0.055}},
      {"leftFoot", "leftLowerLeg", {0, -0.42, 0}, {0.08, 0.045, 0.04}},
      {"leftToes", "leftFoot", {0, -0.06, 0.12}, {0.04, 0.035, 0.02}},
      {"leftToesEnd", "leftToes", {0, 0, 0.06}, {0, 0, 0}},
  };
  return defs;
}

struct Joint {
  std::string name;
  int parent;
  glm::dvec3 offset, world;
  glm::dvec3 radii;
  Side side;
};

std::vector<Joint> joints() {
  std::vector<Joint> out;
  auto index_of = [&](const std::string& name) {
    for (size_t i = 0; i < out.size(); ++i)
      if (out[i].name == name) return int(i);
    return -1;
  };
  auto add = [&](const JointDef& d, bool mirror) {
    std::string name = d.name, parent = d.parent ? d.parent : "";
    Side side = name.rfind("left", 0) == 0 ? Side::kLeft : Side::kCentre;
    if (mirror) {
      name = "right" + name.substr(4);
      if (parent.rfind("left", 0) == 0) parent = "right" + parent.substr(4);
      side = Side::kRight;
    }
    const int p = parent.empty() ? -1 : index_of(parent);
    const glm::dvec3 offset = mirror ? glm::dvec3(-d.offset.x, d.offset.y, d.offset.z) : d.offset;
    out.push_back({name, p, offset, (p < 0 ? glm::dvec3(0.0) : out[size_t(p)].world) + offset, d.radii, side});
  };
  for (const JointDef& d : joint_defs()) add(d, false);
  for (const JointDef& d : joint_defs())
    if (std::string(d.name).rfind("left", 0) == 0) add(d, true);
  return out;
}

struct Mesh {
  std::vector<float> positions, normals, weights;
  std::vector<uint8_t> joint_ids;
  std::vector<uint16_t> indices;
};

// An ellipsoid from `a` to `b` (overlapping its ends a little), skinned to `joint`.
void add_ellipsoid(Mesh& m, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& radii, int joint) {
  constexpr int kRings = 8, kSegments = 12;
  const glm::dvec3 axis = glm::normalize(b - a);
  const glm::dvec3 ref = std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  const glm::dvec3 e2 = glm::normalize(ref - glm::dot(ref, axis) * axis), e3 = glm::cross(axis, e2);
  const glm::dvec3 centre = 0.5 * (a + b);
  const glm::dvec3 r(std::max(radii.x, 0.5 * glm::length(b - a) * 1.08), radii.y, radii.z);
  const auto first = uint16_t(m.positions.size() / 3);
  for (int i = 0; i <= kRings; ++i) {
    const double theta = M_PI * i / kRings;
    for (int j = 0; j <= kSegments; ++j) {
      const double phi = 2 * M_PI * j / kSegments;
      const glm::dvec3 u(std::cos(theta), std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi));
      const glm::dvec3 p = centre + axis * (u.x * r.x) + e2 * (u.y * r.y) + e3 * (u.z * r.z);
      const glm::dvec3 n = glm::normalize(axis * (u.x / r.x) + e2 * (u.y / r.y) + e3 * (u.z / r.z));
      m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
      const glm::vec3 nf = glm::normalize(glm::vec3(n));
      m.normals.insert(m.normals.end(), {nf.x, nf.y, nf.z});
      m.joint_ids.insert(m.joint_ids.end(), {uint8_t(joint), 0, 0, 0});
      m.weights.insert(m.weights.end(), {1, 0, 0, 0});
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      const auto v = uint16_t(first + i * (kSegments + 1) + j), w = uint16_t(v + kSegments + 1);
      if (i > 0) m.indices.insert(m.indices.end(), {v, uint16_t(v + 1), w});
      if (i < kRings - 1) m.indices.insert(m.indices.end(), {uint16_t(v + 1), uint16_t(w + 1), w});
    }
}

int add_typed_accessor(GltfDocument& doc, const void* data, size_t bytes, int component, int64_t count, const char* type) {
  return doc.append("accessors", ojson{{"bufferView", doc.add_buffer_view(data, bytes)},
                                       {"componentType", component},
                                       {"count", count},
                                       {"type", type}});
}

ojson primitive(GltfDocument& doc, const Mesh& m, int material) {
  const int64_t n = int64_t(m.positions.size() / 3);
  std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], m.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], m.positions[i]);
  }
  ojson attributes{{"POSITION", doc.add_float_accessor(m.positions, "VEC3", n, lo, hi)},
                   {"NORMAL", doc.add_float_accessor(m.normals, "VEC3", n)},
                   {"JOINTS_0", add_typed_accessor(doc, m.joint_ids.data(), m.joint_ids.size(), 5121, n, "VEC4")},
                   {"WEIGHTS_0", doc.add_float_accessor(m.weights, "VEC4", n)}};
  const int indices = add_typed_accessor(doc, m.indices.data(), m.indices.size() * 2, 5123, int64_t(m.indices.size()), "SCALAR");
  return {{"attributes", attributes}, {"indices", indices}, {"material", material}};
}

}  // namespace

GltfDocument mannequin_document(bool with_mesh) {
  const std::vector<Joint> js = joints();
  GltfDocument doc;
  doc.json["asset"] = {{"version", "2.0"}, {"generator", "c2g2 built-in mannequin"}};
  doc.json["scene"] = 0;
  ojson nodes = ojson::array();
  for (size_t i = 0; i < js.size(); ++i) {
    ojson node{{"name", js[i].name}, {"translation", {js[i].offset.x, js[i].offset.y, js[i].offset.z}}};
    ojson children = ojson::array();
    for (size_t c = 0; c < js.size(); ++c)
      if (js[c].parent == int(i)) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
  }
  doc.json["nodes"] = nodes;
  ojson scene_nodes = ojson::array({0});
  if (with_mesh) {
    Mesh parts[3];
    for (size_t i = 0; i < js.size(); ++i) {
      if (js[i].radii.x <= 0) continue;
      for (size_t c = 0; c < js.size(); ++c)
        if (js[c].parent == int(i)) {  // the first child carries the bone
          add_ellipsoid(parts[int(js[i].side)], js[i].world, js[c].world, js[i].radii, int(i));
          break;
        }
    }
    const float colours[3][3] = {{0.62f, 0.62f, 0.64f}, {0.22f, 0.42f, 0.85f}, {0.9f, 0.5f, 0.18f}};
    const char* names[3] = {"mannequin_centre", "mannequin_left", "mannequin_right"};
    ojson primitives = ojson::array();
    for (int k = 0; k < 3; ++k) {
      doc.append("materials", ojson{{"name", names[k]},
                                    {"pbrMetallicRoughness",
                                     {{"baseColorFactor", {colours[k][0], colours[k][1], colours[k][2], 1.0}},
                                      {"metallicFactor", 0.0},
                                      {"roughnessFactor", 0.7}}}});
      primitives.push_back(primitive(doc, parts[k], k));
    }
    doc.append("meshes", ojson{{"name", "mannequin"}, {"primitives", primitives}});
    std::vector<float> inverse_bind;
    ojson skin_joints = ojson::array();
    for (size_t i = 0; i < js.size(); ++i) {
      const glm::mat4 ibm = glm::inverse(glm::translate(glm::mat4(1.0f), glm::vec3(js[i].world)));
      inverse_bind.insert(inverse_bind.end(), &ibm[0][0], &ibm[0][0] + 16);
      skin_joints.push_back(i);
    }
    const int ibm = doc.add_float_accessor(inverse_bind, "MAT4", int64_t(js.size()));
    doc.append("skins", ojson{{"name", "mannequin"}, {"inverseBindMatrices", ibm}, {"joints", skin_joints}, {"skeleton", 0}});
    scene_nodes.push_back(doc.append("nodes", ojson{{"name", "mannequin_mesh"}, {"mesh", 0}, {"skin", 0}}));
  }
  doc.json["scenes"] = ojson::array({ojson{{"name", "c2g2 mannequin"}, {"nodes", scene_nodes}}});
  return doc;
}

GltfCharacter default_character(bool with_mesh) {
  return load_gltf_character(mannequin_document(with_mesh), "built-in mannequin");
}

}  // namespace c2g2
