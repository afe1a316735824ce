#include "render/character_model.h"

#include <map>
#include <stdexcept>

#include "render/character_pose.h"
#include "render/png_file.h"

namespace c2g2::viewer {

CharacterModel CharacterModel::load_file(const std::string& path) {
  return CharacterModel(read_gltf_document(path), path);
}

CharacterModel CharacterModel::load_glb(const void* data, std::size_t size, const std::string& label) {
  const std::string bytes(static_cast<const char*>(data), data ? size : 0);
  return CharacterModel(decode_glb(bytes, label), label);
}

CharacterModel::CharacterModel(const GltfDocument& document, std::string label)
    : label_(std::move(label)), hierarchy_(read_gltf_hierarchy(document, label_)) {
  GltfMeshes meshes = read_gltf_meshes(document, hierarchy_, label_);
  if (meshes.primitives.empty())
    throw std::runtime_error(label_ + ": no triangle mesh to draw (skinned by the first skin or attached to a node)");
  skin_ = std::move(meshes.skin);
  primitives_ = std::move(meshes.primitives);
  notes_ = std::move(meshes.notes);
  decode_base_colour_textures(meshes);
  compute_rest_bounds();
}

// Only base colours are drawn, so only their images are decoded, each once.
// An image that does not decode is noted; its material shows its factor only.
void CharacterModel::decode_base_colour_textures(const GltfMeshes& meshes) {
  std::map<int, int> decoded;  // glTF texture → textures_ index or -1
  materials_ = meshes.materials;
  for (std::size_t i = 0; i < materials_.size(); ++i) {
    GltfMaterial& material = materials_[i];
    if (material.base_colour_texture < 0) continue;
    const auto known = decoded.find(material.base_colour_texture);
    if (known != decoded.end()) {
      material.base_colour_texture = known->second;
      continue;
    }
    const GltfTexture& texture = meshes.textures[static_cast<std::size_t>(material.base_colour_texture)];
    int index = -1;
    if (texture.image >= 0 && !meshes.images[static_cast<std::size_t>(texture.image)].bytes.empty()) {
      const GltfImage& image = meshes.images[static_cast<std::size_t>(texture.image)];
      const std::string image_label = label_ + ": image " + std::to_string(texture.image) + " '" + image.name + "'";
      try {
        CharacterTexture decoded_texture{image.name, decode_image(image.bytes.data(), image.bytes.size(), image_label),
                                         texture.wrap_s, texture.wrap_t};
        index = static_cast<int>(textures_.size());
        textures_.push_back(std::move(decoded_texture));
      } catch (const std::exception& error) {
        notes_.push_back(std::string(error.what()) + "; material " + std::to_string(i) + " '" + material.name +
                         "' shows its colour factor only");
      }
    }
    decoded[material.base_colour_texture] = index;
    material.base_colour_texture = index;
  }
}

void CharacterModel::compute_rest_bounds() {
  const std::vector<glm::mat4> world = rest_node_world_matrices(*this);
  const std::vector<glm::mat4> joints = skin_joint_matrices(*this, world);
  for (const GltfPrimitive& primitive : primitives_) {
    for (const GltfVertex& vertex : primitive.vertices) {
      rest_bounds_.extend(primitive.skinned ? skin_position(vertex, joints)
                                            : glm::vec3(world[primitive.node] * glm::vec4(vertex.position, 1.0f)));
    }
  }
}

const GltfMaterial& CharacterModel::material_of(const GltfPrimitive& primitive) const {
  return primitive.material >= 0 ? materials_[primitive.material] : default_material();
}

const GltfMaterial& CharacterModel::default_material() {
  static const GltfMaterial material{"default", glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), -1, GltfAlphaMode::kOpaque, 0.5f, true};
  return material;
}

int CharacterModel::find_node(const std::string& name) const {
  for (int joint : skin_.joint_nodes) {
    if (nodes()[joint].name == name) return joint;
  }
  for (std::size_t i = 0; i < nodes().size(); ++i) {
    if (nodes()[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace c2g2::viewer
