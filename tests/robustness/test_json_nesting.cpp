// Deeply nested JSON is refused before it is parsed, by every reader of
// outside JSON: a 0.2 MB file of brackets used to overflow the stack (in the
// parser's copies and dumps) and kill the process.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "c2g2/c2g2_plugin.h"
#include "core/error.h"
#include "dataset/clip_dataset.h"
#include "file_state.h"
#include "gltf/gltf_document.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/model_pack_manifest.h"
#include "io/safetensors.h"
#include "mocap/joint_map.h"
#include "model/fgd_network.h"
#include "motion/crc32.h"
#include "motion/motion_io.h"
#include "motion/speaker_profile.h"
#include "retarget/retarget_map.h"
#include "test_paths.h"
#include "training/training_recipe.h"

namespace c2g2 {
namespace {
namespace fs = std::filesystem;

constexpr int kHostileDepth = 100000;  // 0.2 MB, far past any stack

std::string deep_arrays(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }
// `{"format": <format>, "extras": [[[...]]]}`: the hostile part sits where
// each format allows free-form or unknown content, after a valid start.
std::string deep_document(const std::string& format) {
  return "{\"format\": \"" + format + "\", \"extras\": " + deep_arrays(kHostileDepth) + "}";
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(test::temp_dir("robustness_json_nesting")) / name;
  fs::create_directories(dir);
  return dir;
}

// Runs `read` and expects the depth refusal naming `label`.
template <class Read>
void expect_depth_refusal(const std::string& label, Read read) {
  try {
    read();
    ADD_FAILURE() << label << ": accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse) << e.what();
    const std::string message = e.what();
    EXPECT_NE(message.find(label), std::string::npos) << message;
    EXPECT_NE(message.find("nests deeper than 64 levels"), std::string::npos) << message;
  }
}

void expect_capi_depth_refusal(c2g2_status status, const std::string& label) {
  EXPECT_EQ(status, C2G2_PARSE);
  const std::string message = c2g2_last_error_message();
  EXPECT_NE(message.find(label), std::string::npos) << message;
  EXPECT_NE(message.find("nests deeper than 64 levels"), std::string::npos) << message;
}

TEST(JsonDepth, CountsBracketsOutsideStringsOnly) {
  EXPECT_NO_THROW(check_json_depth(deep_arrays(kMaxJsonDepth), "ok.json"));
  expect_depth_refusal("one.json", [] { check_json_depth(deep_arrays(kMaxJsonDepth + 1), "one.json"); });
  // Brackets inside strings, and escaped quotes that do not end them.
  const std::string in_string = "{\"a\": \"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"}";
  EXPECT_NO_THROW(check_json_depth(in_string, "strings.json"));
  EXPECT_NO_THROW(parse_json_document(in_string, "strings.json"));
  // Objects count as arrays do.
  std::string objects;
  for (int i = 0; i < 65; ++i) objects += "{\"k\":";
  objects += "0" + std::string(65, '}');
  expect_depth_refusal("objects.json", [&] { parse_json_document(objects, "objects.json"); });
}

TEST(JsonDepth, SyntaxErrorsNameTheLabel) {
  try {
    parse_ordered_json_document("{\"a\": [1, 2", "cut.json");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(e.what()).find("cut.json: not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(JsonNesting, ModelPackManifestAndCAbiLoad) {
  const std::string text = deep_document("c2g2-model-pack");
  expect_depth_refusal("deep pack", [&] { parse_model_pack_manifest(text, "deep pack"); });
  const fs::path pack = scratch("pack");
  test::write_bytes(pack / "manifest.json", text);
  expect_depth_refusal((pack / "manifest.json").string(), [&] { read_model_pack_manifest(pack.string()); });
  c2g2_model* model = nullptr;
  const char weights[8] = {};
  expect_capi_depth_refusal(c2g2_model_load_from_memory(text.data(), text.size(), weights, sizeof weights, "deep pack",
                                                        &model),
                            "deep pack");
  EXPECT_EQ(model, nullptr);
}

TEST(JsonNesting, SafetensorsHeader) {
  const std::string header = "{\"__metadata__\": " + deep_arrays(kHostileDepth) + "}";
  std::string bytes(8, '\0');
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((uint64_t(header.size()) >> (8 * i)) & 0xff);
  bytes += header;
  expect_depth_refusal("deep.safetensors", [&] { SafetensorsFile::from_bytes(bytes, "deep.safetensors"); });
}

TEST(JsonNesting, MotionJsonAndC2mProvenance) {
  const fs::path dir = scratch("motion");
  test::write_bytes(dir / "deep.json", deep_document("c2g2-motion"));
  expect_depth_refusal((dir / "deep.json").string(), [&] { read_motion((dir / "deep.json").string()); });

  // A valid .c2m whose provenance text is replaced by deep JSON, with the
  // header's length, the padding and the checksum made consistent again.
  Motion motion;
  motion.frames = 2;
  motion.dirs.assign(static_cast<size_t>(motion.frames) * motion.spec().bone_count() * 3, 0.f);
  for (size_t i = 0; i < motion.dirs.size(); i += 3) motion.dirs[i + 1] = 1.f;
  const std::string path = (dir / "valid.c2m").string();
  write_motion(path, motion);
  const std::string valid = read_file(path, 1 << 20);
  auto align4 = [](size_t n) { return (n + 3) / 4 * 4; };
  const uint32_t old_provenance = uint32_t(uint8_t(valid[40])) | uint32_t(uint8_t(valid[41])) << 8 |
                                  uint32_t(uint8_t(valid[42])) << 16 | uint32_t(uint8_t(valid[43])) << 24;
  const std::string payload = valid.substr(align4(48 + old_provenance), valid.size() - 4 - align4(48 + old_provenance));
  const std::string provenance = "{\"a\": " + deep_arrays(kHostileDepth) + "}";
  std::string bytes = valid.substr(0, 48);
  for (int i = 0; i < 4; ++i) bytes[40 + i] = static_cast<char>((provenance.size() >> (8 * i)) & 0xff);
  bytes += provenance;
  bytes.resize(align4(bytes.size()), '\0');
  bytes += payload;
  const uint32_t crc = crc32(bytes.data(), bytes.size());
  for (int i = 0; i < 4; ++i) bytes += static_cast<char>((crc >> (8 * i)) & 0xff);
  expect_depth_refusal("deep.c2m", [&] { decode_motion_c2m(bytes, "deep.c2m"); });
}

TEST(JsonNesting, SpeakerProfilesAndReferences) {
  const fs::path dir = scratch("speaker");
  const std::string path = (dir / "deep.json").string();
  test::write_bytes(path, deep_document("c2g2-speaker-profile"));
  expect_depth_refusal(path, [&] { read_speaker_profile(path); });
  expect_depth_refusal(path, [&] { read_speaker_reference(path, 0); });
}

TEST(JsonNesting, RetargetMapsFromFilesAndTheCAbi) {
  const std::string text = deep_document("c2g2-retarget-map");
  const std::string path = (scratch("retarget") / "deep.json").string();
  test::write_bytes(path, text);
  expect_depth_refusal(path, [&] { read_retarget_map(path); });
  c2g2_retarget_map* map = nullptr;
  expect_capi_depth_refusal(c2g2_retarget_map_decode(text.data(), text.size(), "deep map", &map), "deep map");
  EXPECT_EQ(map, nullptr);
}

TEST(JsonNesting, GltfAndGlbCharacters) {
  const std::string json = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + deep_arrays(kHostileDepth) + "}";
  const std::string path = (scratch("gltf") / "deep.gltf").string();
  test::write_bytes(path, json);
  expect_depth_refusal(path, [&] { read_gltf_document(path); });

  std::string chunk = json;
  chunk.resize((chunk.size() + 3) / 4 * 4, ' ');
  auto u32 = [](uint32_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    return s;
  };
  const std::string glb = "glTF" + u32(2) + u32(static_cast<uint32_t>(12 + 8 + chunk.size())) +
                          u32(static_cast<uint32_t>(chunk.size())) + "JSON" + chunk;
  expect_depth_refusal("deep.glb", [&] { decode_glb(glb, "deep.glb"); });
  c2g2_character* character = nullptr;
  expect_capi_depth_refusal(c2g2_character_load_glb(glb.data(), glb.size(), "deep.glb", &character), "deep.glb");
  EXPECT_EQ(character, nullptr);
}

TEST(JsonNesting, TrainingRecipesJointMapsAndDatasetIndexes) {
  const fs::path dir = scratch("offline");
  const std::string recipe = (dir / "recipe.json").string();
  test::write_bytes(recipe, deep_document("c2g2-training-recipe"));
  expect_depth_refusal(recipe, [&] { read_training_recipe(recipe); });

  const std::string joint_map = (dir / "joints.json").string();
  test::write_bytes(joint_map, deep_document("c2g2-joint-map"));
  expect_depth_refusal(joint_map, [&] { read_joint_map(joint_map); });

  const fs::path dataset = dir / "dataset";
  test::write_bytes(dataset / kClipDatasetIndexFile, deep_document("c2g2-clip-dataset"));
  expect_depth_refusal((dataset / kClipDatasetIndexFile).string(),
                       [&] { read_clip_dataset_index(dataset.string()); });
}

TEST(JsonNesting, FgdNetworkManifest) {
  const fs::path dir = scratch("fgd");
  test::write_bytes(dir / "manifest.json", deep_document("c2g2-fgd-network"));
  expect_depth_refusal((dir / "manifest.json").string(), [&] { model::load_fgd_network(dir.string()); });
}

}  // namespace
}  // namespace c2g2
