#include "gltf/gltf_meshes.h"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "core/error.h"
#include "gltf/gltf_accessor.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

constexpr int kTriangles = 4, kTriangleStrip = 5, kTriangleFan = 6;

class MeshReader {
 public:
  MeshReader(const GltfDocument& doc, const GltfHierarchy& hierarchy, const std::string& label)
      : doc_(doc), hierarchy_(hierarchy), label_(label) {}

  GltfMeshes read() {
    read_skin();
    read_images();
    read_textures();
    read_materials();
    for (size_t node = 0; node < hierarchy_.nodes.size(); ++node) read_node_mesh(int(node));
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail_at(const std::string& problem) const { fail(ErrorCode::kParse, label_ + ": " + problem); }
  void note(const std::string& text) { out_.notes.push_back(text); }

  void read_skin() {
    if (hierarchy_.skins.empty()) {
      note("the file has no skin: meshes move rigidly with their nodes");
      return;
    }
    if (hierarchy_.skins.size() > 1) note("only the first of " + std::to_string(hierarchy_.skins.size()) + " skins is drawn");
    const GltfSkin& skin = hierarchy_.skins[0];
    if (skin.joints.size() > std::numeric_limits<std::uint16_t>::max()) fail_at("skin 0 has too many joints");
    out_.skin.joint_nodes = skin.joints;
    if (skin.inverse_bind_matrices < 0) {
      out_.skin.inverse_bind_matrices.assign(skin.joints.size(), glm::mat4(1.0f));
      return;
    }
    const std::vector<float> values =
        read_float_accessor(doc_, skin.inverse_bind_matrices, "MAT4", label_ + ": skin 0 inverseBindMatrices");
    if (values.size() != skin.joints.size() * 16)
      fail_at("skin 0 has " + std::to_string(values.size() / 16) + " inverse bind matrices for " +
              std::to_string(skin.joints.size()) + " joints");
    for (size_t joint = 0; joint < skin.joints.size(); ++joint)
      out_.skin.inverse_bind_matrices.push_back(glm::make_mat4(&values[joint * 16]));
  }

  // GltfDocument has moved a .gltf's image files into the buffer where it
  // found them; an image still named by URI is a missing file or an external
  // image of a .glb, which is not read.
  void read_images() {
    for (size_t i = 0; i < doc_.count("images"); ++i) {
      const ojson& json = doc_.json["images"][i];
      GltfImage image;
      image.name = json.value("uri", json.value("name", std::string()));
      if (json.contains("bufferView")) {
        const ojson& view = doc_.item("bufferViews", json["bufferView"].get<int64_t>(), label_ + ": image " + std::to_string(i));
        const auto* start = doc_.bin.data() + view.value("byteOffset", size_t(0));
        image.bytes.assign(start, start + view.value("byteLength", size_t(0)));
      } else {
        note("image " + std::to_string(i) + " '" + image.name + "' is not embedded (a missing file, or external to a .glb)");
      }
      out_.images.push_back(std::move(image));
    }
  }

  void read_textures() {
    for (size_t i = 0; i < doc_.count("textures"); ++i) {
      const ojson& json = doc_.json["textures"][i];
      GltfTexture texture;
      texture.image = json.value("source", -1);
      if (texture.image >= 0) doc_.item("images", texture.image, label_ + ": texture " + std::to_string(i));  // in range
      if (json.contains("sampler")) {
        const ojson& sampler = doc_.item("samplers", json["sampler"].get<int64_t>(), label_ + ": texture " + std::to_string(i));
        texture.wrap_s = sampler.value("wrapS", texture.wrap_s);
        texture.wrap_t = sampler.value("wrapT", texture.wrap_t);
      }
      out_.textures.push_back(texture);
    }
  }

  void read_materials() {
    for (size_t i = 0; i < doc_.count("materials"); ++i) {
      const ojson& json = doc_.json["materials"][i];
      GltfMaterial material;
      material.name = json.value("name", std::string());
      const std::string owner = "material " + std::to_string(i) + " '" + material.name + "'";
      const ojson pbr = json.value("pbrMetallicRoughness", ojson::object());
      const std::vector<float> factor = pbr.value("baseColorFactor", std::vector<float>{1, 1, 1, 1});
      if (factor.size() != 4) fail_at(owner + " has a baseColorFactor of " + std::to_string(factor.size()) + " numbers");
      material.base_colour_factor = glm::make_vec4(factor.data());
      const std::string alpha_mode = json.value("alphaMode", std::string("OPAQUE"));
      if (alpha_mode == "MASK") material.alpha_mode = GltfAlphaMode::kMask;
      if (alpha_mode == "BLEND") material.alpha_mode = GltfAlphaMode::kBlend;
      material.alpha_cutoff = json.value("alphaCutoff", material.alpha_cutoff);
      material.double_sided = json.value("doubleSided", false);
      int tex_coord = 0;
      if (pbr.contains("baseColorTexture")) {
        const ojson& texture = pbr["baseColorTexture"];
        material.base_colour_texture = texture.at("index").get<int>();
        doc_.item("textures", material.base_colour_texture, label_ + ": " + owner);  // in range
        tex_coord = texture.value("texCoord", 0);
        if (tex_coord != 0) note(owner + ": base colour from TEXCOORD_" + std::to_string(tex_coord));
      }
      out_.materials.push_back(material);
      base_colour_tex_coords_.push_back(tex_coord);
    }
  }

  void read_node_mesh(int node_index) {
    const GltfNode& node = hierarchy_.nodes[size_t(node_index)];
    if (node.mesh < 0) return;
    const std::string owner = hierarchy_.node_label(node_index);
    const ojson& mesh = doc_.item("meshes", node.mesh, label_ + ": " + owner);
    if (node.skin >= 0) doc_.item("skins", node.skin, label_ + ": " + owner);  // in range
    const std::string mesh_label = "mesh " + std::to_string(node.mesh) + " '" + mesh.value("name", std::string()) + "'";
    if (node.skin > 0) {
      note(mesh_label + " is skinned by skin " + std::to_string(node.skin) + ", not drawn (only the first skin is)");
      return;
    }
    const ojson primitives = mesh.value("primitives", ojson::array());
    for (size_t p = 0; p < primitives.size(); ++p)
      read_primitive(primitives[p], node_index, node.skin == 0, mesh_label + " primitive " + std::to_string(p));
  }

  void read_primitive(const ojson& source, int node, bool skinned, const std::string& where) {
    const int mode = source.value("mode", kTriangles);
    if (mode != kTriangles && mode != kTriangleStrip && mode != kTriangleFan) {
      note(where + ": mode " + std::to_string(mode) + " (points or lines) is not drawn");
      return;
    }
    GltfPrimitive primitive;
    primitive.node = node;
    primitive.skinned = skinned;
    primitive.material = source.value("material", -1);
    if (primitive.material >= int(out_.materials.size()))
      fail_at(where + " uses material " + std::to_string(primitive.material) + " of " + std::to_string(out_.materials.size()));
    const ojson attributes = source.value("attributes", ojson::object());
    auto attribute = [&](const std::string& name) { return attributes.value(name, -1); };
    const std::string at = label_ + ": " + where;
    if (attribute("POSITION") < 0) fail_at(where + " has no POSITION");

    const std::vector<float> positions = read_float_accessor(doc_, attribute("POSITION"), "VEC3", at + " POSITION");
    const size_t vertex_count = positions.size() / 3;
    if (vertex_count == 0) return;
    if (vertex_count > GltfMeshes::kMaxVertices) fail_at(where + " has " + std::to_string(vertex_count) + " vertices");
    primitive.vertices.resize(vertex_count);
    for (size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].position = glm::make_vec3(&positions[v * 3]);

    const int tex_coord_set = primitive.material >= 0 ? base_colour_tex_coords_[size_t(primitive.material)] : 0;
    const int uv_accessor = attribute("TEXCOORD_" + std::to_string(tex_coord_set));
    if (uv_accessor >= 0) {
      const std::vector<float> uvs = read_vertex_floats(uv_accessor, "VEC2", 2, vertex_count, at + " TEXCOORD");
      for (size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].uv = glm::make_vec2(&uvs[v * 2]);
    }
    if (skinned) read_skinning(primitive, attribute("JOINTS_0"), attribute("WEIGHTS_0"), where);

    primitive.indices = read_triangles(source, mode, vertex_count, where);
    if (primitive.indices.empty()) return;

    const int normal_accessor = attribute("NORMAL");
    if (normal_accessor >= 0) {
      const std::vector<float> normals = read_vertex_floats(normal_accessor, "VEC3", 3, vertex_count, at + " NORMAL");
      for (size_t v = 0; v < vertex_count; ++v) primitive.vertices[v].normal = glm::make_vec3(&normals[v * 3]);
    } else {
      compute_normals(primitive);
    }
    out_.primitives.push_back(std::move(primitive));
  }

  // One `components`-wide element per vertex.
  template <typename Value>
  void check_per_vertex(const std::vector<Value>& values, size_t components, size_t vertex_count,
                        const std::string& what) const {
    if (values.size() != vertex_count * components)
      fail(ErrorCode::kParse, what + " has " + std::to_string(values.size() / components) + " elements for " +
                                  std::to_string(vertex_count) + " vertices");
  }

  std::vector<float> read_vertex_floats(int accessor, const char* type, size_t components, size_t vertex_count,
                                        const std::string& what) const {
    std::vector<float> values = read_float_accessor(doc_, accessor, type, what);
    check_per_vertex(values, components, vertex_count, what);
    return values;
  }

  void read_skinning(GltfPrimitive& primitive, int joints_accessor, int weights_accessor, const std::string& where) {
    if (joints_accessor < 0 || weights_accessor < 0) fail_at(where + " is skinned but lacks JOINTS_0 or WEIGHTS_0");
    const size_t vertex_count = primitive.vertices.size();
    const std::string joints_label = label_ + ": " + where + " JOINTS_0";
    const std::vector<uint32_t> joints = read_unsigned_accessor(doc_, joints_accessor, "VEC4", joints_label);
    check_per_vertex(joints, 4, vertex_count, joints_label);
    const std::vector<float> weights =
        read_vertex_floats(weights_accessor, "VEC4", 4, vertex_count, label_ + ": " + where + " WEIGHTS_0");
    const size_t joint_count = out_.skin.joint_nodes.size();
    for (size_t v = 0; v < vertex_count; ++v) {
      GltfVertex& vertex = primitive.vertices[v];
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const uint32_t joint = joints[v * 4 + size_t(k)];
        const float weight = weights[v * 4 + size_t(k)];
        if (!(weight >= 0.0f)) fail_at(where + " WEIGHTS_0 of vertex " + std::to_string(v) + " is negative or NaN");
        if (joint >= joint_count) {
          if (weight == 0.0f) continue;  // unused slots may hold any index
          fail_at(where + " JOINTS_0 of vertex " + std::to_string(v) + " is joint " + std::to_string(joint) + " of " +
                  std::to_string(joint_count));
        }
        vertex.joints[size_t(k)] = static_cast<std::uint16_t>(joint);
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

  std::vector<uint32_t> read_triangles(const ojson& source, int mode, size_t vertex_count, const std::string& where) const {
    std::vector<uint32_t> order;
    if (source.contains("indices")) {
      order = read_unsigned_accessor(doc_, source["indices"].get<int64_t>(), "SCALAR", label_ + ": " + where + " indices");
      for (uint32_t index : order)
        if (index >= vertex_count)
          fail_at(where + " has index " + std::to_string(index) + " of " + std::to_string(vertex_count) + " vertices");
    } else {
      order.resize(vertex_count);
      for (size_t v = 0; v < vertex_count; ++v) order[v] = uint32_t(v);
    }
    if (mode == kTriangles) {
      order.resize(order.size() - order.size() % 3);
      return order;
    }
    std::vector<uint32_t> triangles;
    for (size_t i = 2; i < order.size(); ++i) {
      if (mode == kTriangleStrip) {
        // Every other strip triangle is reversed to keep one winding.
        const bool odd = (i % 2) == 1;
        triangles.insert(triangles.end(), {order[odd ? i - 1 : i - 2], order[odd ? i - 2 : i - 1], order[i]});
      } else {
        triangles.insert(triangles.end(), {order[0], order[i - 1], order[i]});
      }
    }
    return triangles;
  }

  static void compute_normals(GltfPrimitive& primitive) {
    std::vector<glm::vec3> sums(primitive.vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
      const uint32_t a = primitive.indices[t], b = primitive.indices[t + 1], c = primitive.indices[t + 2];
      const glm::vec3 face = glm::cross(primitive.vertices[b].position - primitive.vertices[a].position,
                                        primitive.vertices[c].position - primitive.vertices[a].position);
      sums[a] += face;
      sums[b] += face;
      sums[c] += face;
    }
    for (size_t v = 0; v < sums.size(); ++v) {
      const float length = glm::length(sums[v]);
      primitive.vertices[v].normal = length > 0.0f ? sums[v] / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }

  const GltfDocument& doc_;
  const GltfHierarchy& hierarchy_;
  const std::string& label_;
  GltfMeshes out_;
  std::vector<int> base_colour_tex_coords_;  // per material
};

}  // namespace

GltfMeshes read_gltf_meshes(const GltfDocument& doc, const GltfHierarchy& hierarchy, const std::string& label) {
  try {
    return MeshReader(doc, hierarchy, label).read();
  } catch (const nlohmann::json::exception& e) {
    fail(ErrorCode::kParse, label + ": malformed mesh, material or texture: " + e.what());
  }
}

}  // namespace c2g2
