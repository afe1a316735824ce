// What a renderer draws of a glTF character, on the CPU: the first skin's
// joints and inverse bind matrices, triangle lists with skinning attributes,
// base-colour materials, the textures they sample and the images' encoded
// bytes (decoding is the renderer's). Things left out (points and lines,
// meshes of other skins, images not in the file) are noted, not fatal.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "gltf/gltf_document.h"
#include "gltf/gltf_hierarchy.h"

namespace c2g2 {

// One vertex as the GPU takes it.
struct GltfVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};                     // the set the material's base colour uses
  std::array<std::uint16_t, 4> joints{};  // indices into GltfMeshSkin::joint_nodes
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};  // sum to 1
};

struct GltfPrimitive {
  std::vector<GltfVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list (strips and fans unrolled)
  int material = -1;                   // -1: the renderer's default
  int node = -1;                       // the node instancing the mesh
  bool skinned = false;                // false: moves rigidly with `node`
};

enum class GltfAlphaMode { kOpaque, kMask, kBlend };

struct GltfMaterial {
  std::string name;
  glm::vec4 base_colour_factor{1.0f};  // linear RGBA
  int base_colour_texture = -1;        // index into GltfMeshes::textures; -1: none
  GltfAlphaMode alpha_mode = GltfAlphaMode::kOpaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

struct GltfTexture {
  int image = -1;      // index into GltfMeshes::images; -1: none
  int wrap_s = 10497;  // glTF / GL wrap mode (GL_REPEAT)
  int wrap_t = 10497;
};

struct GltfImage {
  std::string name;                // its URI, or its name when it has none
  std::vector<std::uint8_t> bytes;  // PNG / JPEG as stored; empty when not embedded (noted)
};

struct GltfMeshSkin {
  std::vector<int> joint_nodes;                  // node index per joint
  std::vector<glm::mat4> inverse_bind_matrices;  // one per joint
};

struct GltfMeshes {
  static constexpr std::size_t kMaxVertices = 16u << 20;  // per primitive; refuses absurd files

  GltfMeshSkin skin;  // empty when the file has no skin
  std::vector<GltfPrimitive> primitives;
  std::vector<GltfMaterial> materials;
  std::vector<GltfTexture> textures;
  std::vector<GltfImage> images;
  std::vector<std::string> notes;  // one line per thing left out
};

// Throws kParse "<label>: ..." naming the mesh, primitive, attribute or
// accessor at fault (missing POSITION, indices or joints out of range,
// accessors reading past their data, ...).
GltfMeshes read_gltf_meshes(const GltfDocument& doc, const GltfHierarchy& hierarchy, const std::string& label);

}  // namespace c2g2
