// A character's drawable data read from glTF (tinygltf): node hierarchy,
// the first skin, triangle meshes with skinning attributes and base-colour
// materials. CPU only; CharacterRenderer puts it on the GPU.
#ifndef C2G2_VIEWER_RENDER_CHARACTER_MODEL_H
#define C2G2_VIEWER_RENDER_CHARACTER_MODEL_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/bounds.h"
#include "render/rgba_image.h"

namespace c2g2::viewer {

struct CharacterNode {
  std::string name;
  int parent = -1;  // node index; -1 for a root
  // Rest transform (a node given as a matrix is decomposed into these).
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
};

struct CharacterVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  std::array<std::uint16_t, 4> joints{};  // indices into CharacterSkin::joint_nodes
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};  // sum to 1
};

struct CharacterPrimitive {
  std::vector<CharacterVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list
  int material = -1;                   // -1: CharacterModel::default_material()
  int node = -1;                       // the node instancing the mesh
  bool skinned = false;                // false: moves rigidly with `node`
};

enum class AlphaMode { kOpaque, kMask, kBlend };

struct CharacterMaterial {
  std::string name;
  glm::vec4 base_colour_factor{1.0f};  // linear RGBA
  int base_colour_texture = -1;        // index into CharacterModel::textures(), -1: none
  AlphaMode alpha_mode = AlphaMode::kOpaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

struct CharacterTexture {
  std::string name;
  RgbaImage image;     // sRGB-encoded colours
  int wrap_s = 10497;  // glTF / GL wrap mode (GL_REPEAT)
  int wrap_t = 10497;
};

struct CharacterSkin {
  std::vector<int> joint_nodes;                   // node index per skin joint
  std::vector<glm::mat4> inverse_bind_matrices;  // one per joint
};

class CharacterModel {
 public:
  static constexpr std::size_t kMaxVertices = 16u << 20;  // per primitive; refuses absurd files

  // A .glb or .gltf file (by extension, any case); external buffers and
  // images are read next to it. Throws std::runtime_error naming the file and
  // the problem (missing, not glTF, no skin, accessor out of range, ...).
  static CharacterModel load_file(const std::string& path);
  // A .glb in memory (e.g. c2g2_clip_encode_glb). `label` names it in errors.
  static CharacterModel load_glb(const void* data, std::size_t size, const std::string& label);

  const std::string& label() const { return label_; }
  const std::vector<CharacterNode>& nodes() const { return nodes_; }
  const CharacterSkin& skin() const { return skin_; }
  const std::vector<CharacterPrimitive>& primitives() const { return primitives_; }
  const std::vector<CharacterMaterial>& materials() const { return materials_; }
  const std::vector<CharacterTexture>& textures() const { return textures_; }
  // Things the loader skipped or warned about (points/lines, meshes of other
  // skins, missing or undecodable images), one line each, for the UI to show.
  const std::vector<std::string>& notes() const { return notes_; }

  // The material of a primitive (its own or the default grey).
  const CharacterMaterial& material_of(const CharacterPrimitive& primitive) const;
  static const CharacterMaterial& default_material();

  // Every node index, parents before their children.
  const std::vector<int>& nodes_parents_first() const { return nodes_parents_first_; }
  // First node of that name, preferring skin joints; -1 when none.
  int find_node(const std::string& name) const;
  // World-space box of the mesh in its rest pose (skinned on the CPU).
  const Bounds& rest_bounds() const { return rest_bounds_; }

 private:
  friend class CharacterModelBuilder;
  std::string label_;
  std::vector<CharacterNode> nodes_;
  std::vector<int> nodes_parents_first_;
  CharacterSkin skin_;
  std::vector<CharacterPrimitive> primitives_;
  std::vector<CharacterMaterial> materials_;
  std::vector<CharacterTexture> textures_;
  std::vector<std::string> notes_;
  Bounds rest_bounds_;
};

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_CHARACTER_MODEL_H
