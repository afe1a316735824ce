#include "gltf/gltf_character.h"

#include <tiny_gltf.h>

#include <cmath>
#include <map>

#include "core/error.h"
#include "gltf/node_transform.h"

namespace c2g2 {
namespace {

std::string node_label(const tinygltf::Model& m, int node) {
  const std::string& name = m.nodes[size_t(node)].name;
  return "node " + std::to_string(node) + (name.empty() ? "" : " '" + name + "'");
}

bool uniform(const glm::dvec3& s) {
  const double m = std::max({std::abs(s.x), std::abs(s.y), std::abs(s.z)});
  return std::abs(s.x - s.y) <= 1e-4 * m && std::abs(s.x - s.z) <= 1e-4 * m;
}

std::string scale_text(const glm::dvec3& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", s.x, s.y, s.z);
  return buf;
}

// Floats of an accessor, normalised integers converted as glTF defines them.
std::vector<float> accessor_floats(const tinygltf::Model& m, int index, int components, const std::string& where) {
  if (index < 0 || size_t(index) >= m.accessors.size()) fail(ErrorCode::kParse, where + ": accessor out of range");
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  if (a.sparse.isSparse) fail(ErrorCode::kParse, where + ": sparse animation accessors are not supported");
  if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components)
    fail(ErrorCode::kParse, where + ": accessor " + std::to_string(index) + " has the wrong type");
  if (a.bufferView < 0) return std::vector<float>(a.count * size_t(components), 0.0f);
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const tinygltf::Buffer& b = m.buffers[size_t(v.buffer)];
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
  const size_t stride = v.byteStride ? v.byteStride : size_t(size * components);
  const size_t start = v.byteOffset + a.byteOffset;
  if (a.count && start + (a.count - 1) * stride + size_t(size * components) > b.data.size())
    fail(ErrorCode::kParse, where + ": accessor " + std::to_string(index) + " lies outside its buffer");
  std::vector<float> out;
  out.reserve(a.count * size_t(components));
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = b.data.data() + start + i * stride;
    for (int c = 0; c < components; ++c) {
      const unsigned char* q = p + c * size;
      float x;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&x, q, 4); break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: x = std::max(float(*reinterpret_cast<const int8_t*>(q)) / 127.0f, -1.0f); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = float(*q) / 255.0f; break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          int16_t s;
          std::memcpy(&s, q, 2);
          x = std::max(float(s) / 32767.0f, -1.0f);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t s;
          std::memcpy(&s, q, 2);
          x = float(s) / 65535.0f;
          break;
        }
        default: fail(ErrorCode::kParse, where + ": unsupported accessor component type");
      }
      if (!std::isfinite(x)) fail(ErrorCode::kParse, where + ": accessor " + std::to_string(index) + " holds NaN or Inf");
      out.push_back(x);
    }
  }
  return out;
}

// Every node in scene order, parents first.
void collect_subtree(const tinygltf::Model& m, int node, std::vector<int>& out, int depth) {
  if (depth > 256) fail(ErrorCode::kParse, "node hierarchy deeper than 256 (a cycle?)");
  out.push_back(node);
  for (int c : m.nodes[size_t(node)].children) collect_subtree(m, c, out, depth + 1);
}

std::vector<GltfClip> read_clips(const tinygltf::Model& m, const std::map<int, int>& joint_of_node, const std::string& label) {
  std::vector<GltfClip> clips;
  for (size_t ai = 0; ai < m.animations.size(); ++ai) {
    const tinygltf::Animation& a = m.animations[ai];
    GltfClip clip;
    clip.name = a.name.empty() ? "animation_" + std::to_string(ai) : a.name;
    for (const tinygltf::AnimationChannel& ch : a.channels) {
      const auto joint = joint_of_node.find(ch.target_node);
      if (joint == joint_of_node.end() || (ch.target_path != "rotation" && ch.target_path != "translation")) continue;
      const std::string where = label + ": animation '" + clip.name + "'";
      if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size()) fail(ErrorCode::kParse, where + ": sampler out of range");
      const tinygltf::AnimationSampler& s = a.samplers[size_t(ch.sampler)];
      ClipChannel c;
      c.joint = joint->second;
      c.path = ch.target_path == "rotation" ? ClipChannel::Path::kRotation : ClipChannel::Path::kTranslation;
      c.interpolation = s.interpolation == "STEP"          ? ClipInterpolation::kStep
                        : s.interpolation == "CUBICSPLINE" ? ClipInterpolation::kCubicSpline
                                                           : ClipInterpolation::kLinear;
      c.times = accessor_floats(m, s.input, 1, where);
      c.values = accessor_floats(m, s.output, c.path == ClipChannel::Path::kRotation ? 4 : 3, where);
      const size_t per_key = (c.path == ClipChannel::Path::kRotation ? 4 : 3) * (c.interpolation == ClipInterpolation::kCubicSpline ? 3 : 1);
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
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  // Images are not needed for retargeting and may be missing.
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);
  std::string err, warn;
  const std::string glb = encode_glb(document, document.source_dir);
  if (!loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                   static_cast<unsigned>(glb.size()), document.source_dir))
    fail(ErrorCode::kParse, label + ": not a readable glTF 2.0 file: " + err);

  // Parents of every node, and the nodes that make up the skeleton.
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) {
      if (c < 0 || size_t(c) >= m.nodes.size() || parent[size_t(c)] != -1)
        fail(ErrorCode::kParse, label + ": " + node_label(m, int(i)) + " has an invalid or shared child");
      parent[size_t(c)] = int(i);
    }
  GltfCharacter out;
  out.label = label;
  out.skinned = !m.skins.empty();
  std::vector<char> member(m.nodes.size(), 0);
  if (out.skinned) {
    for (int j : m.skins[0].joints) {
      if (j < 0 || size_t(j) >= m.nodes.size()) fail(ErrorCode::kParse, label + ": skin 0 names a missing node");
      member[size_t(j)] = 1;
    }
    // Plain nodes between two joints belong to the skeleton too.
    for (int j : m.skins[0].joints) {
      std::vector<int> path;
      for (int p = parent[size_t(j)]; p >= 0 && !member[size_t(p)]; p = parent[size_t(p)]) path.push_back(p);
      if (!path.empty() && parent[size_t(path.back())] >= 0 && member[size_t(parent[size_t(path.back())])])
        for (int p : path) member[size_t(p)] = 1;
    }
  } else {
    std::fill(member.begin(), member.end(), 1);
  }
  std::vector<int> order;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (parent[i] < 0) collect_subtree(m, int(i), order, 0);
  std::map<int, int> joint_of_node;
  CharacterSkeleton& sk = out.skeleton;
  int root_parent = -2;  // node above the skeleton's roots; -1 for the scene
  for (int node : order) {
    if (!member[size_t(node)]) continue;
    int p = parent[size_t(node)];
    const NodeTransform trs = node_transform(document.json["nodes"][size_t(node)], label + ": " + node_label(m, node));
    CharacterJoint j;
    j.name = m.nodes[size_t(node)].name.empty() ? "node_" + std::to_string(node) : m.nodes[size_t(node)].name;
    j.node = node;
    j.translation = trs.translation;
    j.rotation = trs.rotation;
    j.scale = trs.scale.x;
    if (trs.scale.x <= 0 || trs.scale.y <= 0 || trs.scale.z <= 0)
      fail(ErrorCode::kInvalidArgument, label + ": " + node_label(m, node) + " has a negative or zero scale " +
                                            scale_text(trs.scale) + " (a mirrored joint cannot be retargeted)");
    if (!uniform(trs.scale)) {
      if (!m.nodes[size_t(node)].children.empty())
        fail(ErrorCode::kInvalidArgument, label + ": " + node_label(m, node) + " has a non-uniform scale " +
                                              scale_text(trs.scale) +
                                              " above other joints; apply the scale in your modelling tool and export again");
      j.scale = 1.0;  // a leaf's own scale moves nothing
    }
    if (p >= 0 && member[size_t(p)]) {
      j.parent = joint_of_node.at(p);
    } else {
      if (root_parent != -2 && root_parent != p)
        fail(ErrorCode::kInvalidArgument, label + ": the skeleton has roots under different nodes (" +
                                              (root_parent < 0 ? std::string("scene") : node_label(m, root_parent)) +
                                              " and " + (p < 0 ? std::string("scene") : node_label(m, p)) + ")");
      root_parent = p;
    }
    joint_of_node[node] = sk.joint_count();
    sk.joints.push_back(std::move(j));
  }
  // World transform above the roots.
  glm::dmat4 above(1.0);
  for (int p = root_parent; p >= 0; p = parent[size_t(p)]) above = node_transform(document.json["nodes"][size_t(p)], label).matrix() * above;
  const NodeTransform world = decompose(above);
  if (!uniform(world.scale) || world.scale.x <= 0)
    fail(ErrorCode::kInvalidArgument, label + ": the nodes above the skeleton have a non-uniform or negative scale " +
                                          scale_text(world.scale));
  sk.root_parent_translation = world.translation;
  sk.root_parent_rotation = world.rotation;
  sk.root_parent_scale = world.scale.x;
  sk.validate(label);
  out.clips = read_clips(m, joint_of_node, label);
  out.document = std::move(document);
  return out;
}

GltfCharacter read_gltf_character(const std::string& path) { return load_gltf_character(read_gltf_document(path), path); }

}  // namespace c2g2
