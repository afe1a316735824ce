// The retarget pipeline behind `c2g2 retarget`: outputs, previews, and the
// awkward characters the issue names (no skin, no humanoid joints,
// centimetres, z up, scaled parents), each handled or refused clearly.
#include <gtest/gtest.h>

#include <stb/stb_image.h>

#include <filesystem>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "gltf/gltf_character.h"
#include "io/atomic_file.h"
#include "mannequin/mannequin.h"
#include "mocap/bvh_reader.h"
#include "pipeline/retarget_job.h"
#include "plugin_test_support.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using B = HumanoidBone;

std::string error_of(const RetargetJob& job) {
  try {
    run_retarget_job(job, test::generated_take());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// The mannequin's glTF with one node changed, written to `path`.
std::string edited_mannequin(const std::string& path, const std::function<void(nlohmann::ordered_json&)>& edit) {
  GltfDocument doc = mannequin_document();
  edit(doc.json);
  write_gltf_document(path, doc);
  return path;
}

int node_named(const nlohmann::ordered_json& gltf, const std::string& name) {
  for (size_t i = 0; i < gltf["nodes"].size(); ++i)
    if (gltf["nodes"][i].value("name", "") == name) return int(i);
  return -1;
}

TEST(RetargetJob, WritesTheAnimatedMannequinTheTedBvhAndAPreview) {
  const std::string dir = test::temp_dir("job");
  RetargetJob job;
  job.out = dir + "/take.glb";
  job.ted_bvh = dir + "/ted.bvh";
  job.preview = dir + "/preview.png";
  const RetargetJobReport report = run_retarget_job(job, test::generated_take());
  EXPECT_EQ(report.written, (std::vector<std::string>{job.out, job.ted_bvh, job.preview}));
  EXPECT_NE(report.text().find("matched"), std::string::npos);
  const GltfCharacter back = read_gltf_character(job.out);
  ASSERT_EQ(back.clips.size(), 1u);
  EXPECT_EQ(back.clips[0].name, "c2g2_gestures");
  EXPECT_NEAR(back.clips[0].duration, double(test::generated_take().frames - 1) / 15.0, 1e-5);
  EXPECT_EQ(read_bvh(job.ted_bvh).frames, test::generated_take().frames);

  // The preview: four 256 × 384 tiles; the character's left (blue) on the
  // image's right, its right (orange) on the left, in every tile.
  const std::string png = read_file(job.preview, 1 << 24);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 4 * 256);
  EXPECT_EQ(h, 384);
  for (int tile = 0; tile < 4; ++tile) {
    double blue_x = 0, orange_x = 0;
    int blue = 0, orange = 0;
    for (int y = 0; y < h; ++y)
      for (int x = tile * 256; x < (tile + 1) * 256; ++x) {
        const unsigned char* p = px + (size_t(y) * size_t(w) + size_t(x)) * 3;
        if (p[2] > p[0] + 40) blue_x += x, ++blue;
        if (p[0] > p[2] + 40) orange_x += x, ++orange;
      }
    ASSERT_GT(blue, 200) << tile;
    ASSERT_GT(orange, 200) << tile;
    EXPECT_GT(blue_x / blue, orange_x / orange) << tile;
  }
  stbi_image_free(px);
}

TEST(RetargetJob, CharacterBvhAndSkeletonOnlyOutputs) {
  const std::string dir = test::temp_dir("job_variants");
  RetargetJob job;
  job.out = dir + "/mannequin.bvh";
  job.mask = "upper";
  run_retarget_job(job, test::generated_take());
  const Bvh bvh = read_bvh(job.out);
  EXPECT_EQ(bvh.joints[0].name, "hips");
  EXPECT_EQ(bvh.frames, test::generated_take().frames);
  job.out = dir + "/skeleton.gltf";
  job.skeleton_only = true;
  const RetargetJobReport report = run_retarget_job(job, test::generated_take());
  const GltfCharacter back = read_gltf_character(job.out);
  EXPECT_FALSE(back.skinned);
  EXPECT_FALSE(back.document.json.contains("meshes"));
  EXPECT_NE(report.text().find("no skin"), std::string::npos);
}

TEST(RetargetJob, BadRequestsFailClearlyAndWriteNothing) {
  const std::string dir = test::temp_dir("job_errors");
  RetargetJob job;
  job.out = dir + "/take.fbx";
  EXPECT_NE(error_of(job).find("must end in .glb, .gltf or .bvh"), std::string::npos);
  job.out = dir + "/take.glb";
  job.preset = "mixamo";
  job.map_file = dir + "/map.json";
  EXPECT_NE(error_of(job).find("not both"), std::string::npos);
  job.map_file.clear();
  job.preset = "blender";
  EXPECT_NE(error_of(job).find("unknown retarget preset 'blender' (known: mixamo, ready_player_me, unreal_mannequin, vrm0, vrm1)"),
            std::string::npos);
  job.preset = "mixamo";  // the mannequin has VRM names, not Mixamo's
  EXPECT_NE(error_of(job).find("no humanoid skeleton found with map 'mixamo'"), std::string::npos);
  job.preset.clear();
  job.character = dir + "/missing.glb";
  EXPECT_NE(error_of(job).find("missing.glb"), std::string::npos);
  job.character.clear();
  job.base_clip = "Idle";
  EXPECT_NE(error_of(job).find("no animation named 'Idle' (the file has: none)"), std::string::npos);
  job.base_clip.clear();
  job.mask = "feet";
  EXPECT_NE(error_of(job).find("unknown mask 'feet'"), std::string::npos);
  // The same checks run without a motion, for callers that make it later.
  EXPECT_THROW(check_retarget_job(job), Error);
  job.mask = "full";
  EXPECT_NO_THROW(check_retarget_job(job));
  EXPECT_FALSE(fs::exists(job.out));
}

TEST(RetargetJob, TheReportSaysHowTheMapWasFoundAndMatchesItsSchema) {
  const std::string dir = test::temp_dir("job_report");
  RetargetJob job;
  job.out = dir + "/take.glb";
  job.report = dir + "/report.json";
  const RetargetJobReport written = run_retarget_job(job, test::generated_take());
  EXPECT_EQ(written.written, (std::vector<std::string>{job.out, job.report}));
  const nlohmann::json report = nlohmann::json::parse(read_file(job.report, 1 << 20));
  EXPECT_EQ(test::schema_errors("retarget_report.schema.json", report), std::vector<std::string>{});
  EXPECT_EQ(test::schema_errors("retarget_detection.schema.json", report["detection"]), std::vector<std::string>{});
  EXPECT_EQ(report["character"], "built-in mannequin");
  EXPECT_EQ(report["map_from"], "detected");
  EXPECT_EQ(report["matched"].size(), 52u);
  EXPECT_EQ(report["detection"]["method"], "names and structure");
  EXPECT_GT(report["detection"]["confidence"].get<double>(), 0.9);
  EXPECT_EQ(report["up"], nlohmann::json::array({0.0, 1.0, 0.0}));
  EXPECT_EQ(report["metres_per_unit"], 1.0);
  bool temporary_left = false;  // written through a staged temporary, renamed into place
  for (const auto& entry : fs::directory_iterator(dir)) temporary_left = temporary_left || entry.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_FALSE(temporary_left);

  // A map file of the mannequin's names: no detection.
  nlohmann::json names = {{"format", "c2g2-retarget-map"}, {"format_version", 1}, {"name", "names"}, {"bones", nlohmann::json::object()}};
  for (const char* bone : {"hips", "spine", "neck", "head", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm",
                           "rightLowerArm", "rightHand"})
    names["bones"][bone] = bone;
  job.map_file = dir + "/names.json";
  write_file_atomic(job.map_file, names.dump());
  run_retarget_job(job, test::generated_take());
  const nlohmann::json from_file = nlohmann::json::parse(read_file(job.report, 1 << 20));
  EXPECT_EQ(test::schema_errors("retarget_report.schema.json", from_file), std::vector<std::string>{});
  EXPECT_TRUE(from_file["detection"].is_null());
  EXPECT_EQ(from_file["map_from"], "file");
  EXPECT_EQ(from_file["map"], "names");
  EXPECT_EQ(from_file["matched"].size(), 10u);

  // Refused before anything is written: not .json, or the same file as the output.
  job = RetargetJob();
  job.out = dir + "/again.glb";
  job.report = dir + "/report.txt";
  EXPECT_NE(error_of(job).find("report.txt: the report must end in .json"), std::string::npos) << error_of(job);
  job.report = dir + "/again.glb";
  EXPECT_NE(error_of(job), "no error");
  EXPECT_FALSE(fs::exists(job.out));
}

// The motion format keeps any float32, but a bone vector of 3e38 (or NaN) has
// no rotation to give: it is refused naming the motion, not the output file.
TEST(RetargetJob, MotionsWithUnusableBoneVectorsAreRefusedNamingTheMotion) {
  const std::string dir = test::temp_dir("job_absurd_motion");
  RetargetJob job;
  job.out = dir + "/take.glb";
  Motion motion = test::generated_take();
  motion.dirs[3 * 5 + 1] = 3e38f;
  try {
    run_retarget_job(job, motion, "absurd.json");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("absurd.json: bone 5 of frame 0"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(job.out));
}

// A map from a file that fits no joint of the character names the file.
TEST(RetargetJob, AMapFileThatFitsNoSkeletonIsNamed) {
  RetargetJob job;
  job.out = test::temp_dir("job_map_file") + "/take.glb";
  job.map_file = test::schema_path("retarget_maps/mixamo.json");
  EXPECT_NE(error_of(job).find("no humanoid skeleton found with map 'mixamo' (" + job.map_file + "): missing"),
            std::string::npos) << error_of(job);
}

TEST(RetargetJob, AwkwardCharactersAreHandledOrRefusedWithAReason) {
  const std::string dir = test::temp_dir("job_characters");
  RetargetJob job;
  job.out = dir + "/out.glb";
  // A non-uniform scale above other joints.
  job.character = edited_mannequin(dir + "/stretched.glb", [](nlohmann::ordered_json& g) {
    g["nodes"][size_t(node_named(g, "upperChest"))]["scale"] = {1.0, 2.0, 1.0};
  });
  const std::string stretched = error_of(job);
  EXPECT_NE(stretched.find("stretched.glb: node 3 'upperChest' has a non-uniform scale (1, 2, 1)"), std::string::npos) << stretched;
  EXPECT_FALSE(fs::exists(job.out));

  // No humanoid joint names at all: the map comes from the skeleton's structure.
  job.character = edited_mannequin(dir + "/robot.glb", [](nlohmann::ordered_json& g) {
    for (size_t i = 0; i < g["nodes"].size(); ++i) g["nodes"][i]["name"] = "part_" + std::to_string(i);
  });
  const RetargetJobReport nameless = run_retarget_job(job, test::generated_take());
  ASSERT_TRUE(nameless.map.detection);
  EXPECT_EQ(nameless.map.detection->method, "structure alone");
  EXPECT_EQ(nameless.map.matched.size(), 52u) << nameless.text();
  EXPECT_NE(nameless.text().find("structure alone"), std::string::npos) << nameless.text();

  // Centimetres, z up, behind a scaled and turned parent: all handled.
  struct Variant {
    const char* name;
    std::function<void(nlohmann::ordered_json&)> edit;
    glm::dvec3 up;
    double metres_per_unit;
  };
  const std::vector<Variant> variants = {
      {"centimetres.glb",
       [](nlohmann::ordered_json& g) {
         for (auto& n : g["nodes"])
           if (n.contains("translation"))
             for (auto& v : n["translation"]) v = v.get<double>() * 100;
       },
       {0, 1, 0}, 0.01},
      {"z_up.glb",
       [](nlohmann::ordered_json& g) {
         auto& hips = g["nodes"][size_t(node_named(g, "hips"))];
         hips["rotation"] = {std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // +90° about x: y up becomes z up
         hips["translation"] = {0.0, 0.0, 0.98};
       },
       {0, 0, 1}, 1.0},
      {"scaled_parent.glb",
       [](nlohmann::ordered_json& g) {
         // An armature node with 0.01 scale above centimetre joints, as FBX imports have.
         for (auto& n : g["nodes"])
           if (n.contains("translation"))
             for (auto& v : n["translation"]) v = v.get<double>() * 100;
         const int hips = node_named(g, "hips");
         g["nodes"].push_back({{"name", "Armature"}, {"scale", {0.01, 0.01, 0.01}}, {"rotation", {0.0, 0.0, 0.0, 1.0}}, {"children", {hips}}});
         g["scenes"][0]["nodes"][0] = g["nodes"].size() - 1;
       },
       {0, 1, 0}, 1.0},
  };
  for (const Variant& v : variants) {
    job.character = edited_mannequin(dir + "/" + v.name, v.edit);
    const RetargetJobReport report = run_retarget_job(job, test::generated_take());
    const GltfCharacter ch = read_gltf_character(job.character);
    const BoundRetargetMap map = bind_retarget_map(detect_retarget_map(ch.skeleton), ch.skeleton, nullptr, v.name);
    EXPECT_GT(glm::dot(map.character_frame[1], v.up), 0.99) << v.name;
    EXPECT_EQ(map.metres_per_unit, v.metres_per_unit) << v.name;
    const test::DirectionCheck check =
        test::check_directions(test::generated_take(), ch.skeleton, map, retarget(source_drivers(test::generated_take()), ch.skeleton, map));
    EXPECT_LE(check.worst_degrees, 3.0) << v.name << " " << check.worst_what;
    EXPECT_EQ(read_gltf_character(job.out).clips.size(), 1u) << v.name;
    EXPECT_FALSE(report.map.notes.empty());
  }
}

}  // namespace
}  // namespace c2g2
