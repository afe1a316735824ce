#include "gltf/gltf_hierarchy.h"

#include "core/error.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

void link_children(GltfHierarchy& h, const std::string& label) {
  const size_t count = h.nodes.size();
  for (size_t i = 0; i < count; ++i)
    for (int child : h.nodes[i].children) {
      if (child < 0 || size_t(child) >= count)
        fail(ErrorCode::kParse, label + ": " + h.node_label(int(i)) + " has child " + std::to_string(child) + " of " +
                                    std::to_string(count) + " nodes");
      if (h.nodes[size_t(child)].parent >= 0)
        fail(ErrorCode::kParse, label + ": " + h.node_label(child) + " has two parents");
      h.nodes[size_t(child)].parent = int(i);
    }
}

// Depth first, children in file order; with one parent per node, nodes left
// out can only sit on a cycle.
void order_parents_first(GltfHierarchy& h, const std::string& label) {
  std::vector<int> stack;
  for (size_t i = h.nodes.size(); i-- > 0;)
    if (h.nodes[i].parent < 0) stack.push_back(int(i));
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    h.parents_first.push_back(node);
    const std::vector<int>& children = h.nodes[size_t(node)].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  if (h.parents_first.size() != h.nodes.size()) fail(ErrorCode::kParse, label + ": the node hierarchy has a cycle");
}

GltfSkin read_skin(const ojson& json, size_t index, size_t node_count, const std::string& label) {
  GltfSkin skin;
  skin.joints = json.value("joints", std::vector<int>());
  skin.inverse_bind_matrices = json.value("inverseBindMatrices", -1);
  const std::string where = label + ": skin " + std::to_string(index);
  if (skin.joints.empty()) fail(ErrorCode::kParse, where + " has no joints");
  for (int joint : skin.joints)
    if (joint < 0 || size_t(joint) >= node_count)
      fail(ErrorCode::kParse, where + " names joint node " + std::to_string(joint) + " of " + std::to_string(node_count));
  return skin;
}

}  // namespace

std::string GltfHierarchy::node_label(int node) const {
  const std::string& name = nodes[size_t(node)].name;
  return "node " + std::to_string(node) + (name.empty() ? "" : " '" + name + "'");
}

GltfHierarchy read_gltf_hierarchy(const GltfDocument& doc, const std::string& label) {
  GltfHierarchy h;
  try {
    h.nodes.resize(doc.count("nodes"));
    for (size_t i = 0; i < h.nodes.size(); ++i) {
      const ojson& json = doc.json["nodes"][i];
      GltfNode& node = h.nodes[i];
      node.name = json.value("name", std::string());
      node.children = json.value("children", std::vector<int>());
      node.rest = node_transform(json, label + ": " + h.node_label(int(i)));
      node.mesh = json.value("mesh", -1);
      node.skin = json.value("skin", -1);
    }
    for (size_t i = 0; i < doc.count("skins"); ++i) h.skins.push_back(read_skin(doc.json["skins"][i], i, h.nodes.size(), label));
  } catch (const nlohmann::json::exception& e) {
    fail(ErrorCode::kParse, label + ": malformed node or skin: " + e.what());
  }
  link_children(h, label);
  order_parents_first(h, label);
  return h;
}

std::vector<int> skeleton_nodes(const GltfHierarchy& h) {
  std::vector<char> member(h.nodes.size(), h.skins.empty());
  if (!h.skins.empty()) {
    const std::vector<int>& joints = h.skins[0].joints;
    for (int j : joints) member[size_t(j)] = 1;
    // A plain node between two joints (walking up from a joint to the next
    // member) is part of the skeleton too.
    for (int j : joints) {
      std::vector<int> path;
      for (int p = h.nodes[size_t(j)].parent; p >= 0 && !member[size_t(p)]; p = h.nodes[size_t(p)].parent) path.push_back(p);
      if (path.empty()) continue;
      const int above = h.nodes[size_t(path.back())].parent;
      if (above >= 0 && member[size_t(above)])
        for (int p : path) member[size_t(p)] = 1;
    }
  }
  std::vector<int> out;
  for (int node : h.parents_first)
    if (member[size_t(node)]) out.push_back(node);
  return out;
}

std::string joint_name(const GltfHierarchy& h, int node) {
  const std::string& name = h.nodes[size_t(node)].name;
  return name.empty() ? "node_" + std::to_string(node) : name;
}

}  // namespace c2g2
