// The built-in default character, made entirely by code (no third-party
// asset): a 1.75 m humanoid mannequin in T-pose, metres, y up, facing +z,
// with VRM 1.0 joint names, five three-joint fingers per hand, and a mesh of
// one ellipsoid per bone skinned rigidly to it (left side blue, right side
// orange, centre grey, so handedness reads at a glance).
#pragma once

#include "gltf/gltf_character.h"
#include "gltf/gltf_document.h"

namespace c2g2 {

// `with_mesh` false gives the skeleton alone (nodes only), for skeleton-only exports.
GltfDocument mannequin_document(bool with_mesh = true);
GltfCharacter default_character(bool with_mesh = true);

}  // namespace c2g2
