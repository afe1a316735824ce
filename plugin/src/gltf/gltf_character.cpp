#include "gltf/gltf_character.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.h"
#include "gltf/gltf_accessor.h"
#include "gltf/gltf_hierarchy.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

bool uniform(const glm::dvec3& s) {
  const double m = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
  return std::abs(s.x - s.y) <= 1e-4 * m && std::abs(s.x - s.z) <= 1e-4 * m;
}

std::string scale_text(const glm::dvec3& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", s.x, s.y, s.z);
  return buf;
}

// The animations' rotation and translation channels that drive a skeleton joint.
std::vector<GltfClip> read_clips(const GltfDocument& doc, const std::map<int, int>& joint_of_node, const std::string& label) {
  std::vector<GltfClip> clips;
  for (size_t ai = 0; ai < doc.count("animations"); ++ai) {
    const ojson& a = doc.json["animations"][ai];
    GltfClip clip;
    clip.name = a.value("name", std::string());
    if (clip.name.empty()) clip.name = "animation_" + std::to_string(ai);
    const std::string where = label + ": animation '" + clip.name + "'";
    const ojson samplers = a.value("samplers", ojson::array());
    for (const ojson& ch : a.value("channels", ojson::array())) {
      const ojson target = ch.value("target", ojson::object());
      const std::string path = target.value("path", std::string());
      const auto joint = joint_of_node.find(target.value("node", -1));
      if (joint == joint_of_node.end() || (path != "rotation" && path != "translation")) continue;
      const int sampler = ch.value("sampler", -1);
      if (sampler < 0 || size_t(sampler) >= samplers.size()) fail(ErrorCode::kParse, where + ": sampler out of range");
      const ojson& s = samplers[size_t(sampler)];
      ClipChannel c;
      c.joint = joint->second;
      c.path = path == "rotation" ? ClipChannel::Path::kRotation : ClipChannel::Path::kTranslation;
      const std::string interpolation = s.value("interpolation", std::string("LINEAR"));
      c.interpolation = interpolation == "STEP"          ? ClipInterpolation::kStep
                        : interpolation == "CUBICSPLINE" ? ClipInterpolation::kCubicSpline
                                                         : ClipInterpolation::kLinear;
      const bool rotation = c.path == ClipChannel::Path::kRotation;
      c.times = read_float_accessor(doc, s.value("input", -1), "SCALAR", where);
      c.values = read_float_accessor(doc, s.value("output", -1), rotation ? "VEC4" : "VEC3", where);
      const size_t per_key = (rotation ? 4 : 3) * (c.interpolation == ClipInterpolation::kCubicSpline ? 3 : 1);
      if (c.values.size() != c.times.size() * per_key) fail(ErrorCode::kParse, where + ": sampler input and output counts differ");
      for (size_t k = 1; k < c.times.size(); ++k)
        if (!(c.times[k] > c.times[k - 1])) fail(ErrorCode::kParse, where + ": key times are not increasing");
      if (!c.times.empty()) clip.duration = std::max(clip.duration, double(c.times.back()));
      clip.channels.push_back(std::move(c));
    }
    clips.push_back(std::move(clip));
  }
  return clips;
}

}  // namespace

GltfCharacter load_gltf_character(GltfDocument document, const std::string& label) {
  const GltfHierarchy h = read_gltf_hierarchy(document, label);
  GltfCharacter out;
  out.label = label;
  out.skinned = !h.skins.empty();
  auto node_label = [&](int node) { return node < 0 ? std::string("scene") : h.node_label(node); };
  std::map<int, int> joint_of_node;
  CharacterSkeleton& sk = out.skeleton;
  int root_parent = -2;  // node above the skeleton's roots; -1 for the scene
  for (int node : skeleton_nodes(h)) {
    const int p = h.nodes[size_t(node)].parent;
    const NodeTransform& trs = h.nodes[size_t(node)].rest;
    CharacterJoint j;
    j.name = joint_name(h, node);
    j.node = node;
    j.translation = trs.translation;
    j.rotation = trs.rotation;
    j.scale = trs.scale.x;
    if (trs.scale.x <= 0 || trs.scale.y <= 0 || trs.scale.z <= 0)
      fail(ErrorCode::kInvalidArgument, label + ": " + node_label(node) + " has a negative or zero scale " +
                                            scale_text(trs.scale) + " (a mirrored joint cannot be retargeted)");
    if (!uniform(trs.scale)) {
      if (!h.nodes[size_t(node)].children.empty())
        fail(ErrorCode::kInvalidArgument, label + ": " + node_label(node) + " has a non-uniform scale " +
                                              scale_text(trs.scale) +
                                              " above other joints; apply the scale in your modelling tool and export again");
      j.scale = 1.0;  // a leaf's own scale moves nothing
    }
    const auto parent_joint = joint_of_node.find(p);
    if (parent_joint != joint_of_node.end()) {
      j.parent = parent_joint->second;
    } else {
      if (root_parent != -2 && root_parent != p)
        fail(ErrorCode::kInvalidArgument, label + ": the skeleton has roots under different nodes (" +
                                              node_label(root_parent) + " and " + node_label(p) + ")");
      root_parent = p;
    }
    joint_of_node[node] = sk.joint_count();
    sk.joints.push_back(std::move(j));
  }
  // World transform above the roots.
  glm::dmat4 above(1.0);
  for (int p = root_parent; p >= 0; p = h.nodes[size_t(p)].parent) above = h.nodes[size_t(p)].rest.matrix() * above;
  const NodeTransform world = decompose(above);
  if (!uniform(world.scale) || world.scale.x <= 0)
    fail(ErrorCode::kInvalidArgument, label + ": the nodes above the skeleton have a non-uniform or negative scale " +
                                          scale_text(world.scale));
  sk.root_parent_translation = world.translation;
  sk.root_parent_rotation = world.rotation;
  sk.root_parent_scale = world.scale.x;
  sk.validate(label);
  try {
    out.clips = read_clips(document, joint_of_node, label);
  } catch (const nlohmann::json::exception& e) {
    fail(ErrorCode::kParse, label + ": malformed animation: " + e.what());
  }
  out.document = std::move(document);
  return out;
}

GltfCharacter read_gltf_character(const std::string& path, const GltfReadOptions& options) {
  return load_gltf_character(read_gltf_document(path, options), path);
}

}  // namespace c2g2
