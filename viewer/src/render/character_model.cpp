#include "render/character_model.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "render/character_pose.h"
#include "render/png_file.h"

namespace c2g2::viewer {

namespace {

constexpr int kGlTriangles = 4;
constexpr int kGlTriangleStrip = 5;
constexpr int kGlTriangleFan = 6;

// Keeps the encoded bytes (image.as_is) instead of decoding every image at
// parse time: only base-colour textures are decoded, later, with errors
// that name the image.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string trim_trailing_newlines(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace

// Turns a parsed tinygltf::Model into a CharacterModel, validating every
// index and accessor range it uses.
class CharacterModelBuilder {
 public:
  // `loader_warnings`: tinygltf's warnings (missing image files, ...), kept as notes.
  CharacterModelBuilder(const tinygltf::Model& gltf, std::string label, const std::string& loader_warnings)
      : gltf_(gltf) {
    result_.label_ = std::move(label);
    std::size_t start = 0;
    while (start < loader_warnings.size()) {
      std::size_t end = loader_warnings.find('\n', start);
      if (end == std::string::npos) end = loader_warnings.size();
      if (end > start) note("glTF loader: " + loader_warnings.substr(start, end - start));
      start = end + 1;
    }
  }

  CharacterModel build() {
    read_nodes();
    read_skin();
    read_materials();
    read_meshes();
    if (result_.primitives_.empty()) fail("no triangle mesh to draw (skinned by the first skin or attached to a node)");
    compute_rest_bounds();
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(result_.label_ + ": " + problem);
  }

  void note(const std::string& text) { result_.notes_.push_back(text); }

  void read_nodes() {
    const std::size_t count = gltf_.nodes.size();
    if (count == 0) fail("the file has no nodes");
    result_.nodes_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const tinygltf::Node& source = gltf_.nodes[i];
      CharacterNode& node = result_.nodes_[i];
      node.name = source.name;
      if (source.matrix.size() == 16) {
        decompose(glm::mat4(glm::make_mat4(source.matrix.data())), node, i);
      } else {
        if (source.translation.size() == 3) {
          node.translation = glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
        }
        if (source.rotation.size() == 4) {
          glm::quat rotation(static_cast<float>(source.rotation[3]), static_cast<float>(source.rotation[0]),
                             static_cast<float>(source.rotation[1]), static_cast<float>(source.rotation[2]));
          if (!(glm::length(rotation) > 1e-6f)) fail("node " + std::to_string(i) + " '" + source.name + "' has a zero rotation");
          node.rotation = glm::normalize(rotation);
        }
        if (source.scale.size() == 3) node.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
      }
      const float* values[] = {&node.translation.x, &node.rotation.x, &node.scale.x};
      const int sizes[] = {3, 4, 3};
      for (int part = 0; part < 3; ++part) {
        for (int k = 0; k < sizes[part]; ++k) {
          if (!std::isfinite(values[part][k])) fail("node " + std::to_string(i) + " '" + source.name + "' has a non-finite transform");
        }
      }
      for (int child : source.children) {
        if (child < 0 || static_cast<std::size_t>(child) >= count) {
          fail("node " + std::to_string(i) + " '" + source.name + "' has child " + std::to_string(child) +
               " of " + std::to_string(count) + " nodes");
        }
        if (result_.nodes_[child].parent >= 0) {
          fail("node " + std::to_string(child) + " '" + gltf_.nodes[child].name + "' has two parents");
        }
        result_.nodes_[child].parent = static_cast<int>(i);
      }
    }
    order_parents_first();
  }

  // glTF node matrices are TRS products (no shear or projection).
  void decompose(const glm::mat4& matrix, CharacterNode& node, std::size_t index) const {
    node.translation = glm::vec3(matrix[3]);
    glm::mat3 basis(matrix);
    node.scale = glm::vec3(glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2]));
    if (!(node.scale.x > 1e-12f && node.scale.y > 1e-12f && node.scale.z > 1e-12f)) {
      fail("node " + std::to_string(index) + " '" + node.name + "' has a matrix with a zero scale");
    }
    if (glm::determinant(basis) < 0.0f) node.scale.x = -node.scale.x;
    basis[0] /= node.scale.x;
    basis[1] /= node.scale.y;
    basis[2] /= node.scale.z;
    node.rotation = glm::normalize(glm::quat_cast(basis));
  }

  void order_parents_first() {
    const std::size_t count = result_.nodes_.size();
    std::vector<std::vector<int>> children(count);
    std::vector<int>& order = result_.nodes_parents_first_;
    for (std::size_t i = 0; i < count; ++i) {
      if (result_.nodes_[i].parent < 0) order.push_back(static_cast<int>(i));
      else children[result_.nodes_[i].parent].push_back(static_cast<int>(i));
    }
    for (std::size_t next = 0; next < order.size(); ++next) {
      for (int child : children[order[next]]) order.push_back(child);
    }
    if (order.size() != count) fail("the node hierarchy has a cycle");
  }

  void read_skin() {
    if (gltf_.skins.empty()) {
      note("the file has no skin: meshes move rigidly with their nodes");
      return;
    }
    if (gltf_.skins.size() > 1) note("only the first of " + std::to_string(gltf_.skins.size()) + " skins is drawn");
    const tinygltf::Skin& skin = gltf_.skins[0];
    if (skin.joints.empty()) fail("skin 0 has no joints");
    if (skin.joints.size() > std::numeric_limits<std::uint16_t>::max()) fail("skin 0 has too many joints");
    for (int joint : skin.joints) {
      if (joint < 0 || static_cast<std::size_t>(joint) >= result_.nodes_.size()) {
        fail("skin 0 names joint node " + std::to_string(joint) + " of " + std::to_string(result_.nodes_.size()));
      }
      result_.skin_.joint_nodes.push_back(joint);
    }
    const std::size_t joints = skin.joints.size();
    if (skin.inverseBindMatrices < 0) {
      result_.skin_.inverse_bind_matrices.assign(joints, glm::mat4(1.0f));
      return;
    }
    const std::vector<float> values = read_floats(skin.inverseBindMatrices, TINYGLTF_TYPE_MAT4, "skin 0 inverseBindMatrices");
    if (values.size() != joints * 16) {
      fail("skin 0 has " + std::to_string(values.size() / 16) + " inverse bind matrices for " + std::to_string(joints) + " joints");
    }
    for (std::size_t joint = 0; joint < joints; ++joint) {
      result_.skin_.inverse_bind_matrices.push_back(glm::make_mat4(&values[joint * 16]));
    }
  }

  void read_materials() {
    for (std::size_t i = 0; i < gltf_.materials.size(); ++i) {
      const tinygltf::Material& source = gltf_.materials[i];
      CharacterMaterial material;
      material.name = source.name;
      const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
      if (factor.size() == 4) material.base_colour_factor = glm::vec4(factor[0], factor[1], factor[2], factor[3]);
      if (source.alphaMode == "MASK") material.alpha_mode = AlphaMode::kMask;
      else if (source.alphaMode == "BLEND") material.alpha_mode = AlphaMode::kBlend;
      material.alpha_cutoff = static_cast<float>(source.alphaCutoff);
      material.double_sided = source.doubleSided;
      material.base_colour_texture = read_texture(source.pbrMetallicRoughness.baseColorTexture.index,
                                                  "material " + std::to_string(i) + " '" + source.name + "'");
      if (source.pbrMetallicRoughness.baseColorTexture.texCoord != 0 && material.base_colour_texture >= 0) {
        note("material '" + source.name + "': base colour from TEXCOORD_" +
             std::to_string(source.pbrMetallicRoughness.baseColorTexture.texCoord));
      }
      result_.materials_.push_back(material);
      base_colour_tex_coords_.push_back(source.pbrMetallicRoughness.baseColorTexture.texCoord);
    }
  }

  // Index into result_.textures_ (each glTF texture decoded once), or -1
  // when the texture or its image is unusable (noted, not fatal: the
  // material then shows its factor only).
  int read_texture(int texture_index, const std::string& owner) {
    if (texture_index < 0) return -1;
    if (static_cast<std::size_t>(texture_index) >= gltf_.textures.size()) {
      fail(owner + " uses texture " + std::to_string(texture_index) + " of " + std::to_string(gltf_.textures.size()));
    }
    auto known = decoded_textures_.find(texture_index);
    if (known != decoded_textures_.end()) return known->second;
    const tinygltf::Texture& texture = gltf_.textures[texture_index];
    if (texture.source < 0 || static_cast<std::size_t>(texture.source) >= gltf_.images.size()) {
      fail("texture " + std::to_string(texture_index) + " uses image " + std::to_string(texture.source) + " of " +
           std::to_string(gltf_.images.size()));
    }
    const tinygltf::Image& image = gltf_.images[texture.source];
    const std::string image_label = result_.label_ + ": image " + std::to_string(texture.source) + " '" +
                                    (image.uri.empty() ? image.name : image.uri) + "'";
    int result = -1;
    if (image.image.empty()) {
      note(image_label + " is missing; " + owner + " shows its colour factor only");
    } else {
      try {
        CharacterTexture decoded;
        decoded.name = image.uri.empty() ? image.name : image.uri;
        decoded.image = image.as_is ? decode_image(image.image.data(), image.image.size(), image_label)
                                    : decoded_copy(image, image_label);
        if (texture.sampler >= 0 && static_cast<std::size_t>(texture.sampler) < gltf_.samplers.size()) {
          decoded.wrap_s = gltf_.samplers[texture.sampler].wrapS;
          decoded.wrap_t = gltf_.samplers[texture.sampler].wrapT;
        }
        result = static_cast<int>(result_.textures_.size());
        result_.textures_.push_back(std::move(decoded));
      } catch (const std::exception& error) {
        note(std::string(error.what()) + "; " + owner + " shows its colour factor only");
      }
    }
    decoded_textures_[texture_index] = result;
    return result;
  }

  // An image tinygltf already decoded (8-bit, 1..4 components) as RGBA.
  static RgbaImage decoded_copy(const tinygltf::Image& image, const std::string& label) {
    if (image.bits != 8 || image.component < 1 || image.component > 4 ||
        image.image.size() != static_cast<std::size_t>(image.width) * image.height * image.component) {
      throw std::runtime_error(label + " is not an 8-bit image");
    }
    RgbaImage rgba(image.width, image.height);
    for (std::size_t p = 0; p < rgba.pixel_count(); ++p) {
      const unsigned char* in = &image.image[p * image.component];
      std::uint8_t* out = &rgba.pixels[p * 4];
      const bool grey = image.component <= 2;
      out[0] = in[0];
      out[1] = grey ? in[0] : in[1];
      out[2] = grey ? in[0] : in[2];
      out[3] = image.component == 2 ? in[1] : image.component == 4 ? in[3] : 255;
    }
    return rgba;
  }

  void read_meshes() {
    for (std::size_t node_index = 0; node_index < gltf_.nodes.size(); ++node_index) {
      const tinygltf::Node& node = gltf_.nodes[node_index];
      if (node.mesh < 0) continue;
      if (static_cast<std::size_t>(node.mesh) >= gltf_.meshes.size()) {
        fail("node " + std::to_string(node_index) + " '" + node.name + "' uses mesh " + std::to_string(node.mesh) +
             " of " + std::to_string(gltf_.meshes.size()));
      }
      if (node.skin >= static_cast<int>(gltf_.skins.size())) {
        fail("node " + std::to_string(node_index) + " '" + node.name + "' uses skin " + std::to_string(node.skin) +
             " of " + std::to_string(gltf_.skins.size()));
      }
      if (node.skin > 0) {
        note("mesh '" + gltf_.meshes[node.mesh].name + "' is skinned by skin " + std::to_string(node.skin) +
             ", not drawn (only the first skin is)");
        continue;
      }
      const tinygltf::Mesh& mesh = gltf_.meshes[node.mesh];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        read_primitive(mesh.primitives[p], static_cast<int>(node_index), node.skin == 0,
                       "mesh " + std::to_string(node.mesh) + " '" + mesh.name + "' primitive " + std::to_string(p));
      }
    }
  }

  void read_primitive(const tinygltf::Primitive& source, int node, bool skinned, const std::string& where) {
    if (source.mode != kGlTriangles && source.mode != kGlTriangleStrip && source.mode != kGlTriangleFan) {
      note(where + ": mode " + std::to_string(source.mode) + " (points or lines) is not drawn");
      return;
    }
    if (source.material >= static_cast<int>(result_.materials_.size())) {
      fail(where + " uses material " + std::to_string(source.material) + " of " + std::to_string(result_.materials_.size()));
    }
    auto attribute = [&source](const char* name) {
      auto found = source.attributes.find(name);
      return found == source.attributes.end() ? -1 : found->second;
    };
    const int position_accessor = attribute("POSITION");
    if (position_accessor < 0) fail(where + " has no POSITION");
    CharacterPrimitive primitive;
    primitive.node = node;
    primitive.skinned = skinned;
    primitive.material = source.material;

    const std::vector<float> positions = read_floats(position_accessor, TINYGLTF_TYPE_VEC3, where + " POSITION");
    const std::size_t vertex_count = positions.size() / 3;
    if (vertex_count == 0) return;
    if (vertex_count > CharacterModel::kMaxVertices) fail(where + " has " + std::to_string(vertex_count) + " vertices");
    primitive.vertices.resize(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].position = glm::make_vec3(&positions[v * 3]);

    const int tex_coord_set = source.material >= 0 ? base_colour_tex_coords_[source.material] : 0;
    const int uv_accessor = attribute(("TEXCOORD_" + std::to_string(tex_coord_set)).c_str());
    if (uv_accessor >= 0) {
      const std::vector<float> uvs = read_vertex_floats(uv_accessor, TINYGLTF_TYPE_VEC2, vertex_count, where + " TEXCOORD");
      for (std::size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].uv = glm::make_vec2(&uvs[v * 2]);
    }
    if (skinned) read_skinning(primitive, attribute("JOINTS_0"), attribute("WEIGHTS_0"), where);

    primitive.indices = read_triangles(source, vertex_count, where);
    if (primitive.indices.empty()) return;

    const int normal_accessor = attribute("NORMAL");
    if (normal_accessor >= 0) {
      const std::vector<float> normals = read_vertex_floats(normal_accessor, TINYGLTF_TYPE_VEC3, vertex_count, where + " NORMAL");
      for (std::size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].normal = glm::make_vec3(&normals[v * 3]);
    } else {
      compute_normals(primitive);
    }
    result_.primitives_.push_back(std::move(primitive));
  }

  void read_skinning(CharacterPrimitive& primitive, int joints_accessor, int weights_accessor, const std::string& where) {
    if (joints_accessor < 0 || weights_accessor < 0) fail(where + " is skinned but lacks JOINTS_0 or WEIGHTS_0");
    const std::size_t vertex_count = primitive.vertices.size();
    const std::vector<std::uint32_t> joints = read_joint_indices(joints_accessor, vertex_count, where + " JOINTS_0");
    const std::vector<float> weights = read_vertex_floats(weights_accessor, TINYGLTF_TYPE_VEC4, vertex_count, where + " WEIGHTS_0");
    const std::size_t joint_count = result_.skin_.joint_nodes.size();
    for (std::size_t v = 0; v < vertex_count; ++v) {
      CharacterVertex& vertex = primitive.vertices[v];
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t joint = joints[v * 4 + k];
        const float weight = weights[v * 4 + k];
        if (!(weight >= 0.0f)) fail(where + " WEIGHTS_0 of vertex " + std::to_string(v) + " is negative or NaN");
        if (joint >= joint_count) {
          if (weight == 0.0f) continue;  // unused slots may hold any index
          fail(where + " JOINTS_0 of vertex " + std::to_string(v) + " is joint " + std::to_string(joint) + " of " +
               std::to_string(joint_count));
        }
        vertex.joints[k] = static_cast<std::uint16_t>(joint);
        vertex.weights[k] = weight;
        sum += weight;
      }
      // Exporters round weights; unweighted vertices follow the skin's first joint.
      if (sum > 0.0f) {
        vertex.weights /= sum;
      } else {
        vertex.weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
        vertex.joints = {};
      }
    }
  }

  std::vector<std::uint32_t> read_triangles(const tinygltf::Primitive& source, std::size_t vertex_count,
                                            const std::string& where) {
    std::vector<std::uint32_t> order;
    if (source.indices >= 0) {
      order = read_indices(source.indices, where + " indices");
      for (std::uint32_t index : order) {
        if (index >= vertex_count) {
          fail(where + " has index " + std::to_string(index) + " of " + std::to_string(vertex_count) + " vertices");
        }
      }
    } else {
      order.resize(vertex_count);
      for (std::size_t v = 0; v < vertex_count; ++v) order[v] = static_cast<std::uint32_t>(v);
    }
    if (source.mode == kGlTriangles) {
      order.resize(order.size() - order.size() % 3);
      return order;
    }
    std::vector<std::uint32_t> triangles;
    for (std::size_t i = 2; i < order.size(); ++i) {
      if (source.mode == kGlTriangleStrip) {
        // Every other strip triangle is reversed to keep one winding.
        const bool odd = (i % 2) == 1;
        triangles.insert(triangles.end(), {order[odd ? i - 1 : i - 2], order[odd ? i - 2 : i - 1], order[i]});
      } else {
        triangles.insert(triangles.end(), {order[0], order[i - 1], order[i]});
      }
    }
    return triangles;
  }

  static void compute_normals(CharacterPrimitive& primitive) {
    std::vector<glm::vec3> sums(primitive.vertices.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
      const std::uint32_t a = primitive.indices[t], b = primitive.indices[t + 1], c = primitive.indices[t + 2];
      const glm::vec3 face = glm::cross(primitive.vertices[b].position - primitive.vertices[a].position,
                                        primitive.vertices[c].position - primitive.vertices[a].position);
      sums[a] += face;
      sums[b] += face;
      sums[c] += face;
    }
    for (std::size_t v = 0; v < sums.size(); ++v) {
      const float length = glm::length(sums[v]);
      primitive.vertices[v].normal = length > 0.0f ? sums[v] / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }

  // --- accessors ---------------------------------------------------------

  struct AccessorView {
    const unsigned char* data = nullptr;  // first element
    std::size_t count = 0;
    std::size_t stride = 0;
    int components = 0;
    int component_type = 0;
    bool normalized = false;
  };

  static int component_count(int type) {
    switch (type) {
      case TINYGLTF_TYPE_SCALAR: return 1;
      case TINYGLTF_TYPE_VEC2: return 2;
      case TINYGLTF_TYPE_VEC3: return 3;
      case TINYGLTF_TYPE_VEC4: return 4;
      case TINYGLTF_TYPE_MAT4: return 16;
      default: return 0;
    }
  }

  AccessorView view(int accessor_index, const std::string& what) const {
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= gltf_.accessors.size()) {
      fail(what + " uses accessor " + std::to_string(accessor_index) + " of " + std::to_string(gltf_.accessors.size()));
    }
    const tinygltf::Accessor& accessor = gltf_.accessors[accessor_index];
    const std::string name = what + " (accessor " + std::to_string(accessor_index) + ")";
    if (accessor.sparse.isSparse) fail(name + " is sparse, which is not supported");
    if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= gltf_.bufferViews.size()) {
      fail(name + " has no buffer view");
    }
    const tinygltf::BufferView& buffer_view = gltf_.bufferViews[accessor.bufferView];
    if (buffer_view.buffer < 0 || static_cast<std::size_t>(buffer_view.buffer) >= gltf_.buffers.size()) {
      fail(name + " uses a missing buffer");
    }
    const tinygltf::Buffer& buffer = gltf_.buffers[buffer_view.buffer];
    AccessorView result;
    result.components = component_count(accessor.type);
    if (result.components == 0) fail(name + " has an unsupported type");
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    if (component_size <= 0) fail(name + " has an unsupported component type " + std::to_string(accessor.componentType));
    const int stride = accessor.ByteStride(buffer_view);
    if (stride <= 0) fail(name + " has an invalid byte stride");
    result.count = accessor.count;
    result.stride = static_cast<std::size_t>(stride);
    result.component_type = accessor.componentType;
    result.normalized = accessor.normalized;
    const std::size_t element_size = static_cast<std::size_t>(component_size) * result.components;
    const std::size_t start = buffer_view.byteOffset + accessor.byteOffset;
    if (result.count > 0) {
      const std::size_t span = (result.count - 1) * result.stride + element_size;
      if (result.count > (std::numeric_limits<std::size_t>::max() - element_size) / result.stride ||
          accessor.byteOffset + span > buffer_view.byteLength) {
        fail(name + " reads past the end of buffer view " + std::to_string(accessor.bufferView) + " (" +
             std::to_string(result.count) + " elements from byte " + std::to_string(accessor.byteOffset) +
             " of a " + std::to_string(buffer_view.byteLength) + "-byte view)");
      }
      if (start + span > buffer.data.size()) {
        fail(name + " reads past the end of buffer " + std::to_string(buffer_view.buffer) + " (byte " +
             std::to_string(start + span) + " of " + std::to_string(buffer.data.size()) + ")");
      }
      result.data = buffer.data.data() + start;
    }
    return result;
  }

  // Component `k` of element `i` as a float (normalised integers mapped to
  // [0, 1] / [-1, 1] as glTF defines).
  static float component_as_float(const AccessorView& accessor, std::size_t i, int k) {
    const unsigned char* at = accessor.data + i * accessor.stride;
    switch (accessor.component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float value;
        std::memcpy(&value, at + 4 * k, 4);
        return value;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return at[k] / 255.0f;
      case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(static_cast<signed char>(at[k]) / 127.0f, -1.0f);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t value;
        std::memcpy(&value, at + 2 * k, 2);
        return value / 65535.0f;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t value;
        std::memcpy(&value, at + 2 * k, 2);
        return std::max(value / 32767.0f, -1.0f);
      }
      default: return std::numeric_limits<float>::quiet_NaN();
    }
  }

  std::vector<float> read_floats(int accessor_index, int expected_type, const std::string& what) const {
    const AccessorView accessor = view(accessor_index, what);
    const int expected_components = component_count(expected_type);
    if (accessor.components != expected_components) {
      fail(what + " has " + std::to_string(accessor.components) + " components, expected " + std::to_string(expected_components));
    }
    if (accessor.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized) {
      fail(what + " is not float or normalised integer data");
    }
    std::vector<float> values(accessor.count * accessor.components);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      for (int k = 0; k < accessor.components; ++k) {
        const float value = component_as_float(accessor, i, k);
        if (!std::isfinite(value)) fail(what + " element " + std::to_string(i) + " is not finite");
        values[i * accessor.components + k] = value;
      }
    }
    return values;
  }

  std::vector<float> read_vertex_floats(int accessor_index, int expected_type, std::size_t vertex_count,
                                        const std::string& what) const {
    std::vector<float> values = read_floats(accessor_index, expected_type, what);
    if (values.size() != vertex_count * component_count(expected_type)) {
      fail(what + " has " + std::to_string(values.size() / component_count(expected_type)) + " elements for " +
           std::to_string(vertex_count) + " vertices");
    }
    return values;
  }

  std::vector<std::uint32_t> read_unsigned(const AccessorView& accessor, const std::string& what) const {
    std::vector<std::uint32_t> values(accessor.count * accessor.components);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      const unsigned char* at = accessor.data + i * accessor.stride;
      for (int k = 0; k < accessor.components; ++k) {
        std::uint32_t value = 0;
        switch (accessor.component_type) {
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: value = at[k]; break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v16;
            std::memcpy(&v16, at + 2 * k, 2);
            value = v16;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&value, at + 4 * k, 4); break;
          default: fail(what + " must hold unsigned integers");
        }
        values[i * accessor.components + k] = value;
      }
    }
    return values;
  }

  std::vector<std::uint32_t> read_indices(int accessor_index, const std::string& what) const {
    const AccessorView accessor = view(accessor_index, what);
    if (accessor.components != 1) fail(what + " must be scalars");
    return read_unsigned(accessor, what);
  }

  std::vector<std::uint32_t> read_joint_indices(int accessor_index, std::size_t vertex_count, const std::string& what) const {
    const AccessorView accessor = view(accessor_index, what);
    if (accessor.components != 4) fail(what + " must be VEC4");
    if (accessor.count != vertex_count) {
      fail(what + " has " + std::to_string(accessor.count) + " elements for " + std::to_string(vertex_count) + " vertices");
    }
    return read_unsigned(accessor, what);
  }

  void compute_rest_bounds() {
    const std::vector<glm::mat4> world = rest_node_world_matrices(result_);
    const std::vector<glm::mat4> joints = skin_joint_matrices(result_, world);
    for (const CharacterPrimitive& primitive : result_.primitives_) {
      for (const CharacterVertex& vertex : primitive.vertices) {
        result_.rest_bounds_.extend(primitive.skinned ? skin_position(vertex, joints)
                                                      : glm::vec3(world[primitive.node] * glm::vec4(vertex.position, 1.0f)));
      }
    }
  }

  const tinygltf::Model& gltf_;
  CharacterModel result_;
  std::vector<int> base_colour_tex_coords_;  // per material
  std::map<int, int> decoded_textures_;      // glTF texture → result_.textures_ index or -1
};

CharacterModel CharacterModel::load_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw std::runtime_error(path + ": no such file");
  const std::string extension = lower_extension(path);
  if (extension != ".glb" && extension != ".gltf") {
    throw std::runtime_error(path + ": not a glTF file (expected .glb or .gltf, got '" + extension + "')");
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_encoded_image, nullptr);
  tinygltf::Model gltf;
  std::string errors, warnings;
  const bool loaded = extension == ".glb" ? loader.LoadBinaryFromFile(&gltf, &errors, &warnings, path)
                                          : loader.LoadASCIIFromFile(&gltf, &errors, &warnings, path);
  if (!loaded) {
    throw std::runtime_error(path + ": cannot read the glTF: " +
                             trim_trailing_newlines(errors.empty() ? "unknown error" : errors));
  }
  return CharacterModelBuilder(gltf, path, warnings).build();
}

CharacterModel CharacterModel::load_glb(const void* data, std::size_t size, const std::string& label) {
  if (data == nullptr || size == 0) throw std::runtime_error(label + ": the .glb is empty");
  if (size > std::numeric_limits<unsigned int>::max()) throw std::runtime_error(label + ": the .glb is over 4 GiB");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_encoded_image, nullptr);
  tinygltf::Model gltf;
  std::string errors, warnings;
  if (!loader.LoadBinaryFromMemory(&gltf, &errors, &warnings, static_cast<const unsigned char*>(data),
                                   static_cast<unsigned int>(size))) {
    throw std::runtime_error(label + ": cannot read the .glb: " +
                             trim_trailing_newlines(errors.empty() ? "unknown error" : errors));
  }
  return CharacterModelBuilder(gltf, label, warnings).build();
}

const CharacterMaterial& CharacterModel::material_of(const CharacterPrimitive& primitive) const {
  return primitive.material >= 0 ? materials_[primitive.material] : default_material();
}

const CharacterMaterial& CharacterModel::default_material() {
  static const CharacterMaterial material{"default", glm::vec4(0.8f, 0.8f, 0.8f, 1.0f), -1, AlphaMode::kOpaque, 0.5f, true};
  return material;
}

int CharacterModel::find_node(const std::string& name) const {
  for (int joint : skin_.joint_nodes) {
    if (nodes_[joint].name == name) return joint;
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace c2g2::viewer
