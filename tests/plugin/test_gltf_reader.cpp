// The glTF character reader that the plugin and the viewer share
// (plugin/src/gltf, c2g2_gltf), on small documents made here and on the
// built-in mannequin: no ../shared data needed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "gltf/gltf_accessor.h"
#include "gltf/gltf_hierarchy.h"
#include "gltf/gltf_meshes.h"
#include "mannequin/mannequin.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using ojson = nlohmann::ordered_json;

GltfDocument document_with_nodes(ojson nodes) {
  GltfDocument doc;
  doc.json = {{"asset", {{"version", "2.0"}}}, {"nodes", std::move(nodes)}};
  return doc;
}

// The message of the kParse error `read` throws, or "" when it does not.
template <typename Read>
std::string parse_error(Read read) {
  try {
    read();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse) << e.what();
    return e.what();
  }
  return "";
}

bool near(const glm::dmat4& a, const glm::dmat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(a[c][r] - b[c][r]) > 1e-12) return false;
  return true;
}

TEST(GltfReader, OrdersAnOutOfOrderNodeListParentsFirst) {
  // hips (2) → spine (0) → head (3); hips → leg (1); a second root (4).
  const GltfDocument doc = document_with_nodes(ojson::array({
      {{"name", "spine"}, {"children", {3}}},
      {{"name", "leg"}},
      {{"name", "hips"}, {"children", {0, 1}}},
      {{"name", "head"}},
      {{"name", "light"}},
  }));
  const GltfHierarchy h = read_gltf_hierarchy(doc, "order.gltf");
  EXPECT_EQ(h.parents_first, (std::vector<int>{2, 0, 3, 1, 4}));  // depth first, children in file order
  EXPECT_EQ(h.nodes[0].parent, 2);
  EXPECT_EQ(h.nodes[3].parent, 0);
  EXPECT_EQ(h.nodes[4].parent, -1);
  // Without a skin every node is a joint, in that order.
  EXPECT_EQ(skeleton_nodes(h), h.parents_first);
}

TEST(GltfReader, RefusesCyclesAndSharedChildrenNamingTheNode) {
  const std::string cycle = parse_error([] {
    read_gltf_hierarchy(document_with_nodes(ojson::array({{{"name", "root"}}, {{"children", {2}}}, {{"children", {1}}}})),
                        "cycle.gltf");
  });
  EXPECT_EQ(cycle, "cycle.gltf: the node hierarchy has a cycle");
  const std::string shared = parse_error([] {
    read_gltf_hierarchy(
        document_with_nodes(ojson::array({{{"children", {2}}}, {{"children", {2}}}, {{"name", "hand"}}})), "shared.gltf");
  });
  EXPECT_EQ(shared, "shared.gltf: node 2 'hand' has two parents");
  const std::string missing = parse_error([] {
    read_gltf_hierarchy(document_with_nodes(ojson::array({{{"name", "root"}, {"children", {7}}}})), "missing.gltf");
  });
  EXPECT_EQ(missing, "missing.gltf: node 0 'root' has child 7 of 1 nodes");
}

TEST(GltfReader, DecomposesATrsMatrixIntoTheSameTransform) {
  const glm::dvec3 t(0.1, 1.2, -0.3), s(2.0, 0.5, 1.5);
  const glm::dquat r = glm::normalize(glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 3))));
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  const NodeTransform d = decompose(m);
  EXPECT_LT(glm::length(d.translation - t), 1e-12);
  EXPECT_LT(glm::length(d.scale - s), 1e-12);
  EXPECT_GT(std::abs(glm::dot(d.rotation, r)), 1 - 1e-12);  // q and -q are one rotation
  EXPECT_TRUE(near(d.matrix(), m));

  // A mirroring matrix keeps its mirror in a negative x scale.
  const glm::dmat4 mirrored = m * glm::scale(glm::dmat4(1.0), glm::dvec3(1, -1, 1));
  const NodeTransform md = decompose(mirrored);
  EXPECT_LT(md.scale.x, 0.0);
  EXPECT_TRUE(near(md.matrix(), mirrored));

  // A node given as a matrix reads as the same TRS as one given by fields.
  ojson matrix = ojson::array();
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) matrix.push_back(m[c][row]);
  const GltfHierarchy h = read_gltf_hierarchy(
      document_with_nodes(ojson::array({{{"matrix", matrix}},
                                         {{"translation", {t.x, t.y, t.z}},
                                          {"rotation", {r.x, r.y, r.z, r.w}},
                                          {"scale", {s.x, s.y, s.z}}}})),
      "trs.gltf");
  EXPECT_TRUE(near(h.nodes[0].rest.matrix(), h.nodes[1].rest.matrix()));
}

TEST(GltfReader, RefusesAZeroRotation) {
  const std::string error = parse_error([] {
    read_gltf_hierarchy(document_with_nodes(ojson::array({{{"name", "hips"}, {"rotation", {0, 0, 0, 0}}}})), "zero.gltf");
  });
  EXPECT_EQ(error, "zero.gltf: node 0 'hips': rotation is zero");
}

TEST(GltfReader, TheSkeletonIsTheFirstSkinsJointsAndThePlainNodesBetweenThem) {
  // scene root (0) → armature (1) → hips (2) → [unnamed plain node] (3) → spine (4); hips → mesh (5).
  GltfDocument doc = document_with_nodes(ojson::array({
      {{"name", "root"}, {"children", {1}}},
      {{"name", "armature"}, {"children", {2}}},
      {{"name", "hips"}, {"children", {3, 5}}},
      {{"children", {4}}},
      {{"name", "spine"}},
      {{"name", "mesh"}},
  }));
  doc.json["skins"] = ojson::array({{{"joints", {4, 2}}}});
  const GltfHierarchy h = read_gltf_hierarchy(doc, "skin.gltf");
  EXPECT_EQ(skeleton_nodes(h), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(joint_name(h, 3), "node_3");
  EXPECT_EQ(joint_name(h, 2), "hips");
}

TEST(GltfReader, ReadsTheMannequinsJointsInTheSdksOrderAndItsSkinnedMeshes) {
  const GltfCharacter character = default_character();
  const GltfHierarchy h = read_gltf_hierarchy(character.document, "mannequin");
  std::vector<std::string> names;
  for (int node : skeleton_nodes(h)) names.push_back(joint_name(h, node));
  EXPECT_EQ(names, character.skeleton.names());  // what the viewer's pose binding relies on

  const GltfMeshes meshes = read_gltf_meshes(character.document, h, "mannequin");
  EXPECT_EQ(meshes.skin.joint_nodes.size(), names.size());
  EXPECT_EQ(meshes.skin.inverse_bind_matrices.size(), names.size());
  EXPECT_EQ(meshes.materials.size(), 3u);
  EXPECT_TRUE(meshes.notes.empty());
  ASSERT_FALSE(meshes.primitives.empty());
  for (const GltfPrimitive& primitive : meshes.primitives) {
    EXPECT_TRUE(primitive.skinned);
    EXPECT_EQ(primitive.indices.size() % 3, 0u);
    for (const GltfVertex& vertex : primitive.vertices) {
      EXPECT_NEAR(vertex.weights.x + vertex.weights.y + vertex.weights.z + vertex.weights.w, 1.0f, 1e-5f);
      EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-3f);
    }
  }
}

// A triangle strip of four vertices (two triangles) with 16-bit indices.
GltfDocument strip_document() {
  GltfDocument doc = document_with_nodes(ojson::array({{{"name", "quad"}, {"mesh", 0}}}));
  const int positions = doc.add_float_accessor({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", 4);
  const uint16_t indices[4] = {0, 1, 2, 3};
  const int view = doc.add_buffer_view(indices, sizeof indices);
  const int index_accessor =
      doc.append("accessors", {{"bufferView", view}, {"componentType", 5123}, {"count", 4}, {"type", "SCALAR"}});
  doc.json["meshes"] = ojson::array(
      {{{"name", "quad"},
        {"primitives", ojson::array({{{"attributes", {{"POSITION", positions}}}, {"indices", index_accessor}, {"mode", 5}}})}}});
  return doc;
}

TEST(GltfReader, UnrollsATriangleStripKeepingOneWinding) {
  const GltfDocument doc = strip_document();
  const GltfHierarchy h = read_gltf_hierarchy(doc, "strip.gltf");
  const GltfMeshes meshes = read_gltf_meshes(doc, h, "strip.gltf");
  ASSERT_EQ(meshes.primitives.size(), 1u);
  const GltfPrimitive& quad = meshes.primitives[0];
  EXPECT_FALSE(quad.skinned);
  EXPECT_EQ(quad.node, 0);
  EXPECT_EQ(quad.indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
  for (const GltfVertex& vertex : quad.vertices) EXPECT_NEAR(vertex.normal.z, 1.0f, 1e-6f);  // computed: no NORMAL
  EXPECT_EQ(meshes.notes, (std::vector<std::string>{"the file has no skin: meshes move rigidly with their nodes"}));
}

TEST(GltfReader, AccessorsAreCheckedAgainstTheirTypeAndTheirBufferView) {
  GltfDocument doc = strip_document();
  EXPECT_EQ(read_float_accessor(doc, 0, "VEC3", "strip.gltf: POSITION").size(), 12u);
  EXPECT_EQ(parse_error([&] { read_float_accessor(doc, 0, "VEC2", "strip.gltf: TEXCOORD"); }),
            "strip.gltf: TEXCOORD (accessor 0) is VEC3, expected VEC2");
  EXPECT_EQ(parse_error([&] { read_float_accessor(doc, 1, "SCALAR", "strip.gltf: times"); }),
            "strip.gltf: times (accessor 1) is not float or normalised integer data");
  EXPECT_EQ(parse_error([&] { read_float_accessor(doc, 9, "SCALAR", "strip.gltf: times"); }),
            "strip.gltf: times names accessors[9], but there are 2");
  doc.json["accessors"][0]["count"] = 5;
  EXPECT_EQ(parse_error([&] { read_float_accessor(doc, 0, "VEC3", "strip.gltf: POSITION"); }),
            "strip.gltf: POSITION (accessor 0) reads past the end of buffer view 0 (5 elements from byte 0 of a "
            "48-byte view)");
  // Normalised unsigned bytes map onto [0, 1].
  const uint8_t bytes[4] = {0, 51, 255, 0};
  const int view = doc.add_buffer_view(bytes, sizeof bytes);
  const int weights = doc.append(
      "accessors", {{"bufferView", view}, {"componentType", 5121}, {"normalized", true}, {"count", 1}, {"type", "VEC4"}});
  EXPECT_EQ(read_float_accessor(doc, weights, "VEC4", "weights"), (std::vector<float>{0.0f, 0.2f, 1.0f, 0.0f}));
}

TEST(GltfReader, ATruncatedOrInvalidGlbNamesTheFile) {
  const std::string dir = test::temp_dir("gltf_reader");
  const std::string whole = dir + "/mannequin.glb";
  write_gltf_document(whole, mannequin_document());
  std::string bytes;
  {
    std::ifstream in(whole, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_NO_THROW(read_gltf_document(whole));

  const std::string truncated = dir + "/truncated.glb";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(parse_error([&] { read_gltf_document(truncated); }),
            truncated + ": GLB length field does not match the file size");

  const std::string garbage = dir + "/garbage.glb";
  std::ofstream(garbage, std::ios::binary) << std::string(100, 'x');
  EXPECT_EQ(parse_error([&] { read_gltf_document(garbage); }), garbage + ": not a GLB file (bad magic)");

  // A length field that agrees with a chunk cut short.
  std::string short_chunk = bytes.substr(0, 40);
  const uint32_t length = uint32_t(short_chunk.size());
  std::memcpy(&short_chunk[8], &length, 4);
  EXPECT_EQ(parse_error([&] { decode_glb(short_chunk, "cut.glb"); }), "cut.glb: truncated GLB chunk");
}

}  // namespace
}  // namespace c2g2
