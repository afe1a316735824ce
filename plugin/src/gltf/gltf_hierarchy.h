// A glTF file's node hierarchy and skins, as both the retargeter (through
// GltfCharacter) and the viewer's renderer read them: every node's rest
// transform, its parent and children, an order with parents first, and which
// nodes make up a character's skeleton. Reading it parses no accessor.
#pragma once

#include <string>
#include <vector>

#include "gltf/gltf_document.h"
#include "gltf/node_transform.h"

namespace c2g2 {

struct GltfNode {
  std::string name;  // as in the file, may be empty
  int parent = -1;   // node index; -1 for a root
  std::vector<int> children;
  NodeTransform rest;  // its TRS fields, or its matrix decomposed
  int mesh = -1;
  int skin = -1;
};

struct GltfSkin {
  std::vector<int> joints;         // node of each joint
  int inverse_bind_matrices = -1;  // accessor; -1: identities
};

struct GltfHierarchy {
  std::vector<GltfNode> nodes;
  // Every node once: depth first from the roots in file order, so each
  // parent comes before its children.
  std::vector<int> parents_first;
  std::vector<GltfSkin> skins;

  // "node 3 'hips'" (without the name when it has none), for messages.
  std::string node_label(int node) const;
};

// Throws kParse "<label>: ..." for malformed node fields, a child out of
// range or with two parents, a cycle, or a skin naming a missing node.
GltfHierarchy read_gltf_hierarchy(const GltfDocument& doc, const std::string& label);

// The nodes a character's skeleton is made of, parents first: the first
// skin's joints plus the plain nodes between two of them, or every node when
// the file has no skin (rigid hierarchies can be animated too).
std::vector<int> skeleton_nodes(const GltfHierarchy& hierarchy);

// The name a skeleton joint gets: its node's, or "node_<index>" for a node
// without one.
std::string joint_name(const GltfHierarchy& hierarchy, int node);

}  // namespace c2g2
