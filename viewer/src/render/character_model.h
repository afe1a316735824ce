// A character's drawable data, read with the SDK's own glTF reader
// (plugin/src/gltf, c2g2_gltf): the node hierarchy, the first skin, triangle
// meshes with skinning attributes and base-colour materials, their textures
// decoded. CPU only; CharacterRenderer puts it on the GPU.
#ifndef C2G2_VIEWER_RENDER_CHARACTER_MODEL_H
#define C2G2_VIEWER_RENDER_CHARACTER_MODEL_H

#include <cstddef>
#include <string>
#include <vector>

#include "gltf/gltf_document.h"
#include "gltf/gltf_hierarchy.h"
#include "gltf/gltf_meshes.h"
#include "render/bounds.h"
#include "render/rgba_image.h"

namespace c2g2::viewer {

struct CharacterTexture {
  std::string name;
  RgbaImage image;     // sRGB-encoded colours
  int wrap_s = 10497;  // glTF / GL wrap mode (GL_REPEAT)
  int wrap_t = 10497;
};

class CharacterModel {
 public:
  // A .glb or .gltf file (by extension, any case); a .gltf's buffers and
  // images are read next to it. Throws std::runtime_error naming the file and
  // the problem (missing, not glTF, accessor out of range, nothing to draw...).
  static CharacterModel load_file(const std::string& path);
  // A .glb in memory (e.g. c2g2_clip_encode_glb). `label` names it in errors.
  static CharacterModel load_glb(const void* data, std::size_t size, const std::string& label);

  const std::string& label() const { return label_; }
  const std::vector<GltfNode>& nodes() const { return hierarchy_.nodes; }
  const GltfHierarchy& hierarchy() const { return hierarchy_; }
  const GltfMeshSkin& skin() const { return skin_; }
  const std::vector<GltfPrimitive>& primitives() const { return primitives_; }
  // The file's materials; base_colour_texture indexes textures() (-1 where
  // the texture could not be decoded).
  const std::vector<GltfMaterial>& materials() const { return materials_; }
  const std::vector<CharacterTexture>& textures() const { return textures_; }
  // Things left out (points/lines, meshes of other skins, missing or
  // undecodable images), one line each, for the UI to show.
  const std::vector<std::string>& notes() const { return notes_; }

  // The material of a primitive (its own or the default grey).
  const GltfMaterial& material_of(const GltfPrimitive& primitive) const;
  static const GltfMaterial& default_material();

  // Every node index, parents before their children.
  const std::vector<int>& nodes_parents_first() const { return hierarchy_.parents_first; }
  // First node of that name, preferring skin joints; -1 when none.
  int find_node(const std::string& name) const;
  // World-space box of the mesh in its rest pose (skinned on the CPU).
  const Bounds& rest_bounds() const { return rest_bounds_; }

 private:
  CharacterModel(const GltfDocument& document, std::string label);
  void decode_base_colour_textures(const GltfMeshes& meshes);
  void compute_rest_bounds();

  std::string label_;
  GltfHierarchy hierarchy_;
  GltfMeshSkin skin_;
  std::vector<GltfPrimitive> primitives_;
  std::vector<GltfMaterial> materials_;
  std::vector<CharacterTexture> textures_;
  std::vector<std::string> notes_;
  Bounds rest_bounds_;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_CHARACTER_MODEL_H
