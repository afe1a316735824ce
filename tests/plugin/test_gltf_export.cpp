// Animated glTF export: tinygltf reads back the character untouched plus
// exactly the retargeted rotations, for the built-in mannequin read from a
// file and for the third-party characters of ../shared/assets, and the
// Khronos validator accepts every third-party export (the mannequin's are
// validated in test_mannequin).
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <set>

#include "gltf/gltf_animation_export.h"
#include "gltf/gltf_character.h"
#include "gltf_validator.h"
#include "mannequin/mannequin.h"
#include "plugin_test_support.h"
#include "retarget/retarget_presets.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

struct Exported {
  GltfCharacter character;
  RetargetResult result;
  std::string input, glb, gltf;
};

// Reads the character at `input`, retargets the generated take onto it with
// `preset` (auto-detection when empty) and writes NAME.glb and NAME.gltf.
Exported export_file(const std::string& input, const std::string& name, const std::string& preset, const std::string& dir) {
  Exported e{read_gltf_character(input), {}, input, {}, {}};
  const BoundRetargetMap map =
      preset.empty() ? bind_retarget_map(detect_retarget_map(e.character.skeleton), e.character.skeleton, nullptr, name)
                     : bind_retarget_map(retarget_preset(preset), e.character.skeleton, &e.character.document.json, name);
  e.result = retarget(source_drivers(test::generated_take()), e.character.skeleton, map);
  GltfDocument doc = e.character.document;
  add_animation(doc, e.character.skeleton, e.result, {"gestures", {{0.5, "stroke", "beat"}, {0.25, "speech_onset", ""}}});
  e.glb = dir + "/" + name + ".glb";
  e.gltf = dir + "/" + name + ".gltf";
  write_gltf_document(e.glb, doc);
  write_gltf_document(e.gltf, doc);
  return e;
}

Exported export_character(const std::string& assets, const test::TestCharacter& c, const std::string& dir) {
  return export_file(assets + "/characters/" + c.name + "/" + c.file, c.name, c.preset, dir);
}

std::set<std::string> issues(const nlohmann::json& report, int severity) {
  std::set<std::string> out;
  for (const auto& m : report["issues"]["messages"])
    if (m["severity"].get<int>() == severity) out.insert(m["code"].get<std::string>() + " at " + m.value("pointer", std::string()));
  return out;
}

tinygltf::Model load(const std::string& path) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;  // decodes the textures too
  std::string err, warn;
  const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path) : loader.LoadASCIIFromFile(&m, &err, &warn, path);
  EXPECT_TRUE(ok) << path << ": " << err;
  return m;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const float* p = reinterpret_cast<const float*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
  return std::vector<float>(p, p + a.count * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type))));
}

std::string accessor_bytes(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const auto* p = reinterpret_cast<const char*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset);
  return std::string(p, v.byteLength);
}

TEST(GltfExport, EveryThirdPartyCharacterExportPassesTheKhronosValidator) {
  C2G2_ASSETS_OR_SKIP(assets);
  C2G2_GLTF_VALIDATOR_OR_SKIP();
  const std::string dir = test::temp_dir("gltf_validator");
  for (const auto& c : test::test_characters()) {
    const Exported e = export_character(assets, c, dir);
    const nlohmann::json input = test::gltf_validator_report(e.input);
    ASSERT_FALSE(input.is_null());
    for (const std::string& out : {e.glb, e.gltf}) {
      const nlohmann::json report = test::gltf_validator_report(out);
      ASSERT_FALSE(report.is_null());
      // Errors: none, except those the input already has (the Quaternius
      // character references 4 image files its distribution lacks).
      for (const std::string& err : issues(report, 0)) EXPECT_TRUE(issues(input, 0).count(err)) << out << ": new error " << err;
      if (input["issues"]["numErrors"].get<int>() == 0) EXPECT_EQ(report["issues"]["numErrors"].get<int>(), 0) << out;
      for (const std::string& w : issues(report, 1)) EXPECT_TRUE(issues(input, 1).count(w)) << out << ": new warning " << w;
      EXPECT_EQ(report["info"]["animationCount"].get<int>(), input["info"]["animationCount"].get<int>() + 1) << out;
    }
  }
}

// The export, read back by tinygltf: the character as it was (meshes,
// skins, materials, textures and their data) plus one new animation of
// LINEAR rotation channels holding exactly the retargeted rotations.
void expect_reloads_as_the_character_plus_the_rotations(const Exported& e) {
  const tinygltf::Model in = load(e.input);
  for (const std::string& path : {e.glb, e.gltf}) {
    const tinygltf::Model out = load(path);
    // The character: meshes, skins, materials, textures and their data as before.
    ASSERT_EQ(out.meshes.size(), in.meshes.size()) << path;
    EXPECT_TRUE(out.materials == in.materials) << path;
    EXPECT_TRUE(out.skins == in.skins) << path;
    EXPECT_TRUE(out.textures == in.textures) << path;
    ASSERT_EQ(out.images.size(), in.images.size()) << path;
    for (size_t i = 0; i < in.images.size(); ++i) {
      EXPECT_EQ(out.images[i].width, in.images[i].width) << path << " image " << i;
      EXPECT_TRUE(out.images[i].image == in.images[i].image) << path << " image " << i;
    }
    for (size_t mi = 0; mi < in.meshes.size(); ++mi)
      for (size_t pi = 0; pi < in.meshes[mi].primitives.size(); ++pi)
        for (const auto& [name, accessor] : in.meshes[mi].primitives[pi].attributes)
          EXPECT_EQ(accessor_bytes(out, out.meshes[mi].primitives[pi].attributes.at(name)), accessor_bytes(in, accessor))
              << path << " mesh " << mi << " " << name;
    ASSERT_EQ(out.animations.size(), in.animations.size() + 1) << path;
    // The new animation: one LINEAR rotation channel per animated joint.
    const tinygltf::Animation& a = out.animations.back();
    EXPECT_EQ(a.name, "gestures");
    int animated = 0;
    for (char x : e.result.rotation_animated) animated += x;
    ASSERT_EQ(int(a.channels.size()), animated) << path;
    const auto& markers = a.extras.Get("c2g2_markers");
    ASSERT_TRUE(markers.IsArray());
    EXPECT_EQ(markers.Get(0).Get("kind").Get<std::string>(), "stroke");
    for (const tinygltf::AnimationChannel& ch : a.channels) {
      const tinygltf::AnimationSampler& s = a.samplers[size_t(ch.sampler)];
      EXPECT_EQ(ch.target_path, "rotation");
      EXPECT_EQ(s.interpolation, "LINEAR");
      const std::vector<float> t = floats(out, s.input), q = floats(out, s.output);
      ASSERT_EQ(int64_t(t.size()), e.result.frames);
      EXPECT_FLOAT_EQ(t.back(), float(double(e.result.frames - 1) / 15.0));
      int joint = -1;
      for (int j = 0; j < e.character.skeleton.joint_count(); ++j)
        if (e.character.skeleton.joints[size_t(j)].node == ch.target_node) joint = j;
      ASSERT_GE(joint, 0);
      for (int64_t f = 0; f < e.result.frames; ++f) {
        const glm::dquat& r = e.result.rotation(f, joint);
        const float* k = q.data() + f * 4;
        EXPECT_NEAR(k[0], r.x, 1e-6);
        EXPECT_NEAR(k[1], r.y, 1e-6);
        EXPECT_NEAR(k[2], r.z, 1e-6);
        EXPECT_NEAR(k[3], r.w, 1e-6);
        EXPECT_NEAR(k[0] * k[0] + k[1] * k[1] + k[2] * k[2] + k[3] * k[3], 1.0f, 2e-6f);
        if (f > 0) EXPECT_GE(k[0] * k[-4] + k[1] * k[-3] + k[2] * k[-2] + k[3] * k[-1], 0.0f);
      }
    }
  }
}

TEST(GltfExport, ReloadsWithTinygltfAsTheMannequinPlusTheRetargetedRotations) {
  const std::string dir = test::temp_dir("gltf_reload_mannequin");
  const std::string input = dir + "/mannequin_input.glb";
  write_gltf_document(input, mannequin_document());
  expect_reloads_as_the_character_plus_the_rotations(export_file(input, "mannequin", "", dir));
}

TEST(GltfExport, ReloadsWithTinygltfAsAThirdPartyCharacterPlusTheRetargetedRotations) {
  C2G2_ASSETS_OR_SKIP(assets);
  const std::string dir = test::temp_dir("gltf_reload");
  for (const auto& c : test::test_characters()) expect_reloads_as_the_character_plus_the_rotations(export_character(assets, c, dir));
}

}  // namespace
}  // namespace c2g2
