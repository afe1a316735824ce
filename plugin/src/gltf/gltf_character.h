// A user's character read from .glb / .gltf: the document to export into, the
// skeleton to retarget onto and the clips it already has.
//
// The skeleton's joints are skeleton_nodes() of the file's hierarchy
// (gltf_hierarchy.h: the first skin's joints with any plain nodes between
// them, or every node without a skin), in its parents-first order, so the
// viewer finds the same joints in the same order. Node matrices are
// decomposed; the checks of CharacterSkeleton apply, and every error names
// the file and node.
#pragma once

#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "gltf/gltf_clip.h"
#include "gltf/gltf_document.h"

namespace c2g2 {

struct GltfCharacter {
  std::string label;  // the file, for messages
  GltfDocument document;
  CharacterSkeleton skeleton;
  bool skinned = false;
  std::vector<GltfClip> clips;
};

GltfCharacter read_gltf_character(const std::string& path, const GltfReadOptions& options = {});
// From a document already in memory (the built-in mannequin, tests).
GltfCharacter load_gltf_character(GltfDocument document, const std::string& label);

}  // namespace c2g2
