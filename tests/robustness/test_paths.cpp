// Paths stay where they belong: a .gltf character's buffer and image URIs may
// name only regular files inside its folder unless the caller allows outside
// ones (never devices or folders), and a viewer script writes only under
// --out. Each refusal names the character file (or script) and the URI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "file_state.h"
#include "gltf/gltf_character.h"
#include "mannequin/mannequin.h"
#include "motion/motion_io.h"
#include "plugin_test_support.h"
#include "run_command.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// A folder holding hero/ (the character's folder) and files beside it.
struct CharacterFolder {
  std::string dir = test::temp_dir("paths");
  std::string hero_dir = dir + "/hero";
  std::string gltf = hero_dir + "/hero.gltf";
  GltfDocument mannequin = default_character(true).document;

  CharacterFolder() {
    fs::create_directories(hero_dir);
    test::write_bytes(dir + "/shared.bin", std::string(mannequin.bin.begin(), mannequin.bin.end()));
    test::write_bytes(hero_dir + "/hero.bin", std::string(mannequin.bin.begin(), mannequin.bin.end()));
  }
  // The mannequin as hero.gltf with its buffer in the file `uri` names, and
  // `image_uri` (when given) as an image.
  void write(const std::string& uri, const std::string& image_uri = "") const {
    json doc = json::parse(encode_gltf_text(mannequin, hero_dir));
    doc["buffers"][0]["uri"] = uri;
    if (!image_uri.empty()) doc["images"] = json::array({json{{"uri", image_uri}}});
    test::write_bytes(gltf, doc.dump());
  }
};

GltfReadOptions outside_allowed() {
  GltfReadOptions options;
  options.allow_outside_folder = true;
  return options;
}

// What read_gltf_character refuses, as its message; "" when it reads the file.
std::string refusal(const std::string& path, const GltfReadOptions& options = {}) {
  try {
    read_gltf_character(path, options);
    return "";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument) << e.what();
    return e.what();
  }
}

TEST(Paths, ABufferInsideTheCharactersFolderIsRead) {
  const CharacterFolder f;
  f.write("hero.bin");
  EXPECT_EQ(refusal(f.gltf), "");
  EXPECT_EQ(read_gltf_character(f.gltf).skeleton.joint_count(), default_character(true).skeleton.joint_count());
}

TEST(Paths, AUriClimbingOutOfTheFolderIsRefusedUnlessAllowed) {
  const CharacterFolder f;
  f.write("../shared.bin");
  EXPECT_EQ(refusal(f.gltf), f.gltf + ": buffers[0] uri \"../shared.bin\" points outside the character's folder " +
                                 fs::absolute(f.hero_dir).string() + " (only allowed when the caller allows outside URIs)");
  EXPECT_EQ(refusal(f.gltf, outside_allowed()), "");
}

TEST(Paths, AnAbsoluteUriIsRefusedUnlessAllowed) {
  const CharacterFolder f;
  const std::string absolute = fs::absolute(f.dir + "/shared.bin").string();
  f.write(absolute);
  EXPECT_NE(refusal(f.gltf).find(f.gltf + ": buffers[0] uri \"" + absolute + "\" points outside"), std::string::npos);
  EXPECT_EQ(refusal(f.gltf, outside_allowed()), "");
}

TEST(Paths, ALinkOutOfTheFolderIsRefusedUnlessAllowed) {
  const CharacterFolder f;
  fs::create_symlink(fs::absolute(f.dir + "/shared.bin"), f.hero_dir + "/link.bin");
  f.write("link.bin");
  EXPECT_NE(refusal(f.gltf).find("uri \"link.bin\" points outside"), std::string::npos);
  EXPECT_EQ(refusal(f.gltf, outside_allowed()), "");
}

TEST(Paths, DevicesAndFoldersAreRefusedEvenWhenOutsideUrisAreAllowed) {
  const CharacterFolder f;
  f.write("/dev/zero");
  EXPECT_NE(refusal(f.gltf).find(f.gltf + ": buffers[0] uri \"/dev/zero\" points outside"), std::string::npos);
  EXPECT_EQ(refusal(f.gltf, outside_allowed()),
            f.gltf + ": buffers[0] uri \"/dev/zero\" names a device or special file, not a regular file");
  fs::create_directory(f.hero_dir + "/textures");
  f.write("textures");
  EXPECT_EQ(refusal(f.gltf, outside_allowed()), f.gltf + ": buffers[0] uri \"textures\" names a folder, not a file");
}

TEST(Paths, AnImageOutsideTheFolderIsRefusedUnlessAllowed) {
  const CharacterFolder f;
  test::write_bytes(f.dir + "/secret.png", "\x89PNG not really");
  f.write("hero.bin", "../secret.png");
  EXPECT_NE(refusal(f.gltf).find(f.gltf + ": images[0] uri \"../secret.png\" points outside"), std::string::npos);
  EXPECT_EQ(refusal(f.gltf, outside_allowed()), "");
  f.write("hero.bin", "/dev/zero.png");  // a missing image stays a URI; a device never is read
  EXPECT_NE(refusal(f.gltf).find("images[0] uri \"/dev/zero.png\" points outside"), std::string::npos);
}

TEST(Paths, TheCommandLineRefusesOutsideUrisUnlessAllowed) {
  const CharacterFolder f;
  f.write("../shared.bin");
  const std::string motion = f.dir + "/take.c2m";
  write_motion(motion, test::generated_take());
  const test::FolderSnapshot folder(f.dir);
  const std::string retarget = std::string(C2G2_CLI_PATH) + " retarget --quiet --motion " + motion + " --character " +
                               f.gltf + " --out " + f.dir + "/out.glb";
  test::CommandRun r = test::run_command(retarget);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(f.gltf + ": buffers[0] uri \"../shared.bin\" points outside"), std::string::npos) << r.output;
  EXPECT_EQ(folder.added(), std::set<std::string>());
  r = test::run_command(retarget + " --allow-outside-uris");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(f.dir + "/out.glb"));
}

#ifdef C2G2_VIEWER_EXE
TEST(Paths, AViewerScriptWritesOnlyUnderItsOutputFolder) {
  const std::string dir = test::temp_dir("paths_viewer");
  const std::string out = dir + "/out";
  const test::FolderSnapshot around(dir);
  for (const json& action : {json{{"action", "export"}, {"path", "../escape.glb"}},
                             json{{"action", "screenshot"}, {"path", dir + "/escape.png"}},
                             json{{"action", "save_session"}, {"path", "sub/../../escape.json"}}}) {
    const std::string script = dir + "/script.json";
    std::ofstream(script) << json{{"format", "c2g2-viewer-script"}, {"format_version", 1}, {"actions", {action}}}.dump();
    const test::CommandRun r = test::run_command(std::string(C2G2_VIEWER_EXE) + " --headless --threads 1 --model " +
                                                 test::default_model_dir() + " --script " + script + " --out " + out);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("script.json: actions[0] (" + action["action"].get<std::string>() + "): path '" +
                            action["path"].get<std::string>() + "' must stay inside the output folder " + out),
              std::string::npos)
        << r.output;
  }
  EXPECT_EQ(around.added(), (std::set<std::string>{"out", "script.json"}));
  EXPECT_TRUE(fs::is_empty(out));
}
#endif

}  // namespace
}  // namespace c2g2
