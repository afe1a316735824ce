// The plugin part of the C ABI (c2g2_plugin.h) through libc2g2.so: the
// built-in mannequin, presets and maps, retargeting with masks and weights,
// the pose at any time, glTF / BVH export, and the error contract. Needs no
// model: the motions are made from the skeleton's mean pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "c2g2/c2g2_plugin.h"
#include "motion/skeleton.h"
#include "schema_validation.h"
#include "test_paths.h"

namespace {

#define ASSERT_C2G2_OK(call) ASSERT_EQ((call), C2G2_OK) << c2g2_last_error_message()

std::string last_error() { return c2g2_last_error_message(); }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `frames` frames of the TED Expressive mean pose with every bone swaying
// about the vertical axis, so frames differ from each other.
std::vector<float> swaying_mean_pose(int64_t frames) {
  const std::vector<float>& mean = c2g2::skeleton_spec(c2g2::SkeletonKind::kTedExpressive).mean_dir_vec;
  std::vector<float> dirs;
  for (int64_t f = 0; f < frames; ++f) {
    const double a = 0.4 * std::sin(0.3 * double(f));
    for (size_t b = 0; b + 2 < mean.size(); b += 3) {
      const double x = mean[b], y = mean[b + 1], z = mean[b + 2];
      dirs.push_back(float(std::cos(a) * x + std::sin(a) * z));
      dirs.push_back(float(y));
      dirs.push_back(float(-std::sin(a) * x + std::cos(a) * z));
    }
  }
  return dirs;
}

class CApiPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_C2G2_OK(c2g2_character_create_mannequin(1, &character_));
    const std::vector<float> dirs = swaying_mean_pose(kFrames);
    ASSERT_C2G2_OK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, kFrames, dirs.data(),
                                      dirs.size(), &motion_));
    ASSERT_C2G2_OK(c2g2_character_joint_count(character_, &joints_));
  }
  void TearDown() override {
    c2g2_motion_destroy(motion_);
    c2g2_character_destroy(character_);
  }
  std::vector<float> pose(const c2g2_clip* clip, double t, int32_t playback = C2G2_PLAYBACK_CLAMP,
                          std::vector<float>* translations = nullptr) {
    std::vector<float> r(size_t(4 * joints_));
    if (translations) translations->assign(size_t(3 * joints_), 0.0f);
    EXPECT_EQ(c2g2_clip_sample_pose(clip, t, playback, r.data(), r.size(), translations ? translations->data() : nullptr,
                                    translations ? translations->size() : 0),
              C2G2_OK)
        << last_error();
    return r;
  }
  static constexpr int64_t kFrames = 30;
  c2g2_character* character_ = nullptr;
  c2g2_motion* motion_ = nullptr;
  int32_t joints_ = 0;
};

// Same rotation: q and -q are equal.
double quat_distance(const float* a, const float* b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return 1.0 - std::fabs(dot);
}

TEST_F(CApiPlugin, TheMannequinHasANamedHierarchy) {
  int32_t hips = -1, parent = 7, arm = -1;
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "hips", &hips));
  ASSERT_C2G2_OK(c2g2_character_joint_parent(character_, hips, &parent));
  EXPECT_EQ(parent, -1);
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "leftUpperArm", &arm));
  const char* name = nullptr;
  ASSERT_C2G2_OK(c2g2_character_joint_name(character_, arm, &name));
  EXPECT_STREQ(name, "leftUpperArm");
  EXPECT_GT(joints_, 40);
  EXPECT_EQ(c2g2_character_find_joint(character_, "tail", &arm), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("'tail'"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_character_joint_name(character_, joints_, &name), C2G2_INVALID_ARGUMENT);
  EXPECT_STREQ(name, "leftUpperArm");  // untouched
}

TEST_F(CApiPlugin, ACharacterEncodesAsGlbAndLoadsBack) {
  size_t size = 0;
  ASSERT_C2G2_OK(c2g2_character_encode_glb(character_, nullptr, 0, &size));
  std::vector<char> glb(size);
  ASSERT_C2G2_OK(c2g2_character_encode_glb(character_, glb.data(), glb.size(), &size));
  ASSERT_GT(size, 1000u);
  EXPECT_EQ(std::string(glb.data(), 4), "glTF");
  c2g2_character* again = nullptr;
  ASSERT_C2G2_OK(c2g2_character_load_glb(glb.data(), glb.size(), "mannequin.glb", &again));
  int32_t joints = 0;
  ASSERT_C2G2_OK(c2g2_character_joint_count(again, &joints));
  EXPECT_EQ(joints, joints_);
  c2g2_character_destroy(again);
  EXPECT_EQ(c2g2_character_encode_glb(character_, glb.data(), 10, &size), C2G2_INVALID_ARGUMENT);
}

// The glb's JSON chunk as a .gltf whose buffer is the file `uri`, and its BIN
// chunk written at `bin_path`.
void split_glb_as_gltf(const std::vector<char>& glb, const std::string& gltf_path, const std::string& uri,
                       const std::string& bin_path) {
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, glb.data() + at, 4);
    return v;
  };
  const uint32_t json_size = u32(12);
  std::string json(glb.data() + 20, json_size);
  const size_t bin_at = 20 + json_size + 8;
  std::ofstream(bin_path, std::ios::binary).write(glb.data() + bin_at, std::streamsize(u32(20 + json_size)));
  const size_t buffer = json.find("\"buffers\":[{");
  ASSERT_NE(buffer, std::string::npos);
  json.insert(buffer + 12, "\"uri\":\"" + uri + "\",");
  std::ofstream(gltf_path) << json;
}

TEST_F(CApiPlugin, OutsideUrisAreRefusedUnlessTheLoadOptionsAllowThem) {
  size_t size = 0;
  ASSERT_C2G2_OK(c2g2_character_encode_glb(character_, nullptr, 0, &size));
  std::vector<char> glb(size);
  ASSERT_C2G2_OK(c2g2_character_encode_glb(character_, glb.data(), glb.size(), &size));
  const std::string dir = c2g2::test::temp_dir("capi_outside_uris");
  std::filesystem::create_directory(dir + "/hero");
  split_glb_as_gltf(glb, dir + "/hero/hero.gltf", "../hero.bin", dir + "/hero.bin");

  c2g2_character* loaded = nullptr;
  EXPECT_EQ(c2g2_character_load_file((dir + "/hero/hero.gltf").c_str(), &loaded), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find(dir + "/hero/hero.gltf: buffers[0] uri \"../hero.bin\" points outside"), std::string::npos)
      << last_error();
  c2g2_character_load_options options;
  c2g2_character_load_options_init(&options);
  EXPECT_EQ(options.allow_outside_uris, 0);
  options.allow_outside_uris = 1;
  ASSERT_C2G2_OK(c2g2_character_load_file_with_options((dir + "/hero/hero.gltf").c_str(), &options, &loaded));
  int32_t joints = 0;
  ASSERT_C2G2_OK(c2g2_character_joint_count(loaded, &joints));
  EXPECT_EQ(joints, joints_);
  c2g2_character_destroy(loaded);
  loaded = nullptr;

  // An older program's struct (the header only) gets the default: refused.
  options.struct_size = 8;
  EXPECT_EQ(c2g2_character_load_file_with_options((dir + "/hero/hero.gltf").c_str(), &options, &loaded),
            C2G2_INVALID_ARGUMENT);
  options.struct_size = sizeof options + 4;
  EXPECT_EQ(c2g2_character_load_file_with_options((dir + "/hero/hero.gltf").c_str(), &options, &loaded),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("c2g2_character_load_options"), std::string::npos) << last_error();
  EXPECT_EQ(loaded, nullptr);
}

TEST_F(CApiPlugin, TheBodysCapsulesFollowTheMannequinsBones) {
  size_t count = 0;
  ASSERT_C2G2_OK(c2g2_character_body_capsules(character_, nullptr, nullptr, 0, &count));
  ASSERT_EQ(count, 11u);  // 4 torso segments, the head, 3 per arm
  std::vector<c2g2_body_capsule> capsules(count);
  ASSERT_C2G2_OK(c2g2_character_body_capsules(character_, nullptr, capsules.data(), capsules.size(), &count));
  int32_t hips = -1, left_hand = -1;
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "hips", &hips));
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "leftHand", &left_hand));
  EXPECT_EQ(capsules[0].part, C2G2_BODY_PART_TORSO);
  EXPECT_EQ(capsules[0].joint, hips);
  EXPECT_NEAR(capsules[0].ay, 0.98f, 0.05f);  // the mannequin's hips, in metres
  const c2g2_body_capsule& hand = capsules[7];
  EXPECT_EQ(hand.part, C2G2_BODY_PART_HAND);
  EXPECT_EQ(hand.side, 1);
  EXPECT_EQ(hand.joint, left_hand);
  EXPECT_GT(hand.ax, 0.5f);  // the left hand lies at +x in the T-pose
  for (const c2g2_body_capsule& c : capsules) EXPECT_GT(c.radius, 0.01f);
  EXPECT_EQ(c2g2_character_body_capsules(character_, nullptr, capsules.data(), 3, &count), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("body capsules needs 11"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_character_body_capsules(nullptr, nullptr, nullptr, 0, &count), C2G2_INVALID_ARGUMENT);
}

TEST_F(CApiPlugin, PresetsAreListedAndUnknownOnesNamed) {
  int32_t count = 0;
  ASSERT_C2G2_OK(c2g2_retarget_preset_count(&count));
  ASSERT_GE(count, 1);
  bool mixamo = false;
  for (int32_t i = 0; i < count; ++i) {
    const char* name = nullptr;
    ASSERT_C2G2_OK(c2g2_retarget_preset_name(i, &name));
    c2g2_retarget_map* map = nullptr;
    ASSERT_C2G2_OK(c2g2_retarget_map_from_preset(name, &map));
    c2g2_retarget_map_destroy(map);
    mixamo = mixamo || std::string(name) == "mixamo";
  }
  EXPECT_TRUE(mixamo);
  c2g2_retarget_map* never = nullptr;
  EXPECT_EQ(c2g2_retarget_map_from_preset("no_such_rig", &never), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("mixamo"), std::string::npos) << "the presets are listed: " << last_error();
  EXPECT_EQ(never, nullptr);
  EXPECT_EQ(c2g2_retarget_map_decode("{\"bones\": 3", 11, "broken.json", &never), C2G2_PARSE);
  EXPECT_NE(last_error().find("broken.json"), std::string::npos) << last_error();
}

TEST_F(CApiPlugin, ADetectedMapTellsItsConfidenceAndReport) {
  c2g2_retarget_map* detected = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget_map_detect(character_, &detected));
  double confidence = -1;
  ASSERT_C2G2_OK(c2g2_retarget_map_detection_confidence(detected, &confidence));
  EXPECT_GT(confidence, 0.9);
  EXPECT_LE(confidence, 1.0);
  size_t size = 0;
  ASSERT_C2G2_OK(c2g2_retarget_map_detection_report(detected, nullptr, 0, &size));
  ASSERT_GT(size, 1u);
  std::vector<char> small(size - 1, 'x');
  EXPECT_EQ(c2g2_retarget_map_detection_report(detected, small.data(), small.size(), &size), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("capacity"), std::string::npos) << last_error();
  EXPECT_EQ(small, std::vector<char>(small.size(), 'x'));
  std::vector<char> text(size);
  size_t written = 0;
  ASSERT_C2G2_OK(c2g2_retarget_map_detection_report(detected, text.data(), text.size(), &written));
  EXPECT_EQ(written, size);
  EXPECT_EQ(text.back(), '\0');
  const nlohmann::json report = nlohmann::json::parse(std::string(text.data()));
  EXPECT_EQ(c2g2::test::schema_errors("retarget_detection.schema.json", report), std::vector<std::string>{});
  EXPECT_EQ(report["method"], "names and structure");
  EXPECT_DOUBLE_EQ(report["confidence"].get<double>(), confidence);
  EXPECT_EQ(report["bones"].size(), 52u);
  // A preset has no detection; bad arguments are named.
  c2g2_retarget_map* preset = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget_map_from_preset("mixamo", &preset));
  EXPECT_EQ(c2g2_retarget_map_detection_confidence(preset, &confidence), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("map 'mixamo' was not detected"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_retarget_map_detection_report(preset, nullptr, 0, &size), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_retarget_map_detection_confidence(detected, nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_retarget_map_detection_confidence(nullptr, &confidence), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_retarget_map_detection_report(detected, text.data(), text.size(), nullptr), C2G2_INVALID_ARGUMENT);
  c2g2_retarget_map_destroy(preset);
  c2g2_retarget_map_destroy(detected);
}

TEST_F(CApiPlugin, PoseAtAnyTimeInterpolatesLoopsAndClamps) {
  c2g2_clip* clip = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, nullptr, &clip));
  int64_t frames = 0;
  double fps = 0, duration = 0;
  ASSERT_C2G2_OK(c2g2_clip_frame_count(clip, &frames));
  ASSERT_C2G2_OK(c2g2_clip_fps(clip, &fps));
  ASSERT_C2G2_OK(c2g2_clip_duration(clip, &duration));
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(fps, 15.0);
  EXPECT_DOUBLE_EQ(duration, (kFrames - 1) / 15.0);

  const std::vector<float> f3 = pose(clip, 3 / 15.0), f4 = pose(clip, 4 / 15.0), mid = pose(clip, 3.5 / 15.0);
  bool moved = false;
  for (int32_t j = 0; j < joints_; ++j) {
    const float* a = &f3[size_t(4 * j)];
    const float* b = &f4[size_t(4 * j)];
    const float* m = &mid[size_t(4 * j)];
    EXPECT_NEAR(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3], 1.0, 1e-5) << "joint " << j;
    // Half way in angle: the midpoint is as far from either end.
    EXPECT_NEAR(quat_distance(a, m), quat_distance(b, m), 1e-5) << "joint " << j;
    moved = moved || quat_distance(a, b) > 1e-6;
  }
  EXPECT_TRUE(moved) << "the swaying motion should move some joints";

  const std::vector<float> first = pose(clip, 0.0), last = pose(clip, duration);
  EXPECT_EQ(pose(clip, -5.0), first);
  EXPECT_EQ(pose(clip, 1e6), last);
  const std::vector<float> looped = pose(clip, duration + 3 / 15.0, C2G2_PLAYBACK_LOOP);
  for (size_t i = 0; i < looped.size(); i += 4) EXPECT_LT(quat_distance(&looped[i], &f3[i]), 1e-6);

  // Bad calls leave the buffers alone.
  std::vector<float> small(8, 42.0f);
  EXPECT_EQ(c2g2_clip_sample_pose(clip, 0.0, C2G2_PLAYBACK_CLAMP, small.data(), small.size(), nullptr, 0),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("rotations"), std::string::npos) << last_error();
  EXPECT_EQ(small, std::vector<float>(8, 42.0f));
  std::vector<float> full(size_t(4 * joints_), 42.0f);
  EXPECT_EQ(c2g2_clip_sample_pose(clip, std::nan(""), C2G2_PLAYBACK_CLAMP, full.data(), full.size(), nullptr, 0),
            C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_clip_sample_pose(clip, 0.0, 5, full.data(), full.size(), nullptr, 0), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(full, std::vector<float>(size_t(4 * joints_), 42.0f));
  c2g2_clip_destroy(clip);
}

TEST_F(CApiPlugin, MasksAndWeightsChooseWhatMoves) {
  c2g2_clip* rest = nullptr;
  c2g2_clip* head_only = nullptr;
  c2g2_clip* full = nullptr;
  c2g2_retarget_options o;
  c2g2_retarget_options_init(&o);
  EXPECT_EQ(o.struct_size, sizeof o);
  EXPECT_EQ(o.weight, 1.0);
  ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, &o, &full));
  o.weight = 0.0;
  ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, &o, &rest));
  o.weight = 1.0;
  o.mask = "head";
  c2g2_retarget_map* map = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget_map_detect(character_, &map));
  ASSERT_C2G2_OK(c2g2_retarget(character_, map, motion_, &o, &head_only));
  int32_t arm = -1, head = -1;
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "leftLowerArm", &arm));
  ASSERT_C2G2_OK(c2g2_character_find_joint(character_, "head", &head));
  const double t = 7 / 15.0;
  const std::vector<float> r = pose(rest, t), h = pose(head_only, t), f = pose(full, t);
  EXPECT_LT(quat_distance(&h[size_t(4 * arm)], &r[size_t(4 * arm)]), 1e-9) << "the head mask keeps the arms at rest";
  EXPECT_GT(quat_distance(&f[size_t(4 * arm)], &r[size_t(4 * arm)]), 1e-6) << "the full mask moves the arms";
  EXPECT_LT(quat_distance(&h[size_t(4 * head)], &f[size_t(4 * head)]), 1e-9) << "the head mask moves the head";

  c2g2_clip* never = nullptr;
  o.mask = "tentacles";
  EXPECT_EQ(c2g2_retarget(character_, map, motion_, &o, &never), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("tentacles"), std::string::npos) << last_error();
  o.mask = nullptr;
  o.weight = 2.0;
  EXPECT_EQ(c2g2_retarget(character_, map, motion_, &o, &never), C2G2_INVALID_ARGUMENT);
  o.weight = 1.0;
  o.base_clip = "idle";
  EXPECT_EQ(c2g2_retarget(character_, map, motion_, &o, &never), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("idle"), std::string::npos) << last_error();
  o.base_clip = nullptr;
  o.struct_size = 4;
  EXPECT_EQ(c2g2_retarget(character_, map, motion_, &o, &never), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("struct_size"), std::string::npos) << last_error();
  EXPECT_EQ(never, nullptr);
  c2g2_retarget_map_destroy(map);
  c2g2_clip_destroy(rest);
  c2g2_clip_destroy(head_only);
  c2g2_clip_destroy(full);
}

TEST_F(CApiPlugin, APoseRetargeterPutsOnePoseAtATimeAsAClipDoes) {
  c2g2_clip* clip = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, nullptr, &clip));
  c2g2_pose_retargeter* live = nullptr;
  ASSERT_C2G2_OK(c2g2_pose_retargeter_create(character_, nullptr, nullptr, &live));
  int32_t joints = 0;
  ASSERT_C2G2_OK(c2g2_pose_retargeter_joint_count(live, &joints));
  EXPECT_EQ(joints, joints_);
  const std::vector<float> dirs = swaying_mean_pose(kFrames);
  const size_t width = dirs.size() / kFrames;
  std::vector<float> previous;
  for (int64_t f = 0; f < kFrames; ++f) {
    std::vector<float> rotations(size_t(4 * joints)), translations(size_t(3 * joints));
    ASSERT_C2G2_OK(c2g2_pose_retargeter_apply(live, dirs.data() + size_t(f) * width, width, rotations.data(),
                                              rotations.size(), translations.data(), translations.size()));
    std::vector<float> clip_translations;
    const std::vector<float> expected = pose(clip, double(f) / 15, C2G2_PLAYBACK_CLAMP, &clip_translations);
    for (int32_t j = 0; j < joints; ++j) {
      EXPECT_LT(quat_distance(&rotations[size_t(4 * j)], &expected[size_t(4 * j)]), 1e-6) << "frame " << f << " joint " << j;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(translations[size_t(3 * j + k)], clip_translations[size_t(3 * j + k)], 1e-5);
      // Each joint stays in one hemisphere from pose to pose, so the game can blend them.
      if (!previous.empty()) {
        const float* a = &rotations[size_t(4 * j)];
        const float* b = &previous[size_t(4 * j)];
        EXPECT_GE(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0f) << "frame " << f << " joint " << j;
      }
    }
    previous = rotations;
  }

  // Bad poses and buffers: a clear error, and the retargeter goes on.
  std::vector<float> rotations(size_t(4 * joints));
  EXPECT_EQ(c2g2_pose_retargeter_apply(live, dirs.data(), width - 1, rotations.data(), rotations.size(), nullptr, 0),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("a pose of 125 floats"), std::string::npos) << last_error();
  std::vector<float> bad(dirs.begin(), dirs.begin() + std::ptrdiff_t(width));
  bad[7] = NAN;
  EXPECT_EQ(c2g2_pose_retargeter_apply(live, bad.data(), width, rotations.data(), rotations.size(), nullptr, 0),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("pose"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_pose_retargeter_apply(live, dirs.data(), width, rotations.data(), rotations.size() - 1, nullptr, 0),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("rotations needs"), std::string::npos) << last_error();
  ASSERT_C2G2_OK(c2g2_pose_retargeter_apply(live, dirs.data(), width, rotations.data(), rotations.size(), nullptr, 0));
  c2g2_pose_retargeter_destroy(live);

  c2g2_retarget_options o;
  c2g2_retarget_options_init(&o);
  o.mask = "tentacles";
  c2g2_pose_retargeter* never = nullptr;
  EXPECT_EQ(c2g2_pose_retargeter_create(character_, nullptr, &o, &never), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("tentacles"), std::string::npos) << last_error();
  EXPECT_EQ(never, nullptr);
  EXPECT_EQ(c2g2_pose_retargeter_create(nullptr, nullptr, nullptr, &never), C2G2_INVALID_ARGUMENT);
  c2g2_pose_retargeter_destroy(nullptr);
  c2g2_clip_destroy(clip);
}

TEST_F(CApiPlugin, APoseRetargeterCapturesAPoseThatRetargetsBackOntoIt) {
  c2g2_pose_retargeter* live = nullptr;
  ASSERT_C2G2_OK(c2g2_pose_retargeter_create(character_, nullptr, nullptr, &live));
  const std::vector<float> dirs = swaying_mean_pose(kFrames);
  const size_t width = dirs.size() / kFrames;
  std::vector<float> posed(size_t(4 * joints_)), captured(width), again(size_t(4 * joints_));
  ASSERT_C2G2_OK(c2g2_pose_retargeter_apply(live, dirs.data() + 5 * width, width, posed.data(), posed.size(), nullptr, 0));
  ASSERT_C2G2_OK(c2g2_pose_retargeter_capture(live, posed.data(), posed.size(), captured.data(), captured.size()));
  ASSERT_C2G2_OK(c2g2_pose_retargeter_apply(live, captured.data(), width, again.data(), again.size(), nullptr, 0));
  // The spine, neck, head and shoulders come back as posed (the forearms' roll
  // within degrees: PoseCapture tests every joint).
  for (const char* name : {"spine", "chest", "upperChest", "neck", "head", "leftShoulder", "rightUpperArm"}) {
    int32_t j = -1;
    ASSERT_C2G2_OK(c2g2_character_find_joint(character_, name, &j));
    EXPECT_LT(quat_distance(&posed[size_t(4 * j)], &again[size_t(4 * j)]), 1e-5) << name;
  }
  // A TED Gesture model's 27 floats, from the same pose.
  std::vector<float> gesture(27);
  ASSERT_C2G2_OK(c2g2_pose_retargeter_capture(live, posed.data(), posed.size(), gesture.data(), gesture.size()));

  // Bad input: named, and nothing written.
  std::vector<float> untouched(width, 7.0f);
  EXPECT_EQ(c2g2_pose_retargeter_capture(live, posed.data(), posed.size() - 4, untouched.data(), width),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("joints, so 4 x"), std::string::npos) << last_error();
  std::vector<float> bad = posed;
  bad[4 * 3 + 1] = NAN;
  EXPECT_EQ(c2g2_pose_retargeter_capture(live, bad.data(), bad.size(), untouched.data(), width), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("rotation 3"), std::string::npos) << last_error();
  std::fill(bad.begin() + 8, bad.begin() + 12, 0.0f);
  bad[4 * 3 + 1] = 0.0f;
  EXPECT_EQ(c2g2_pose_retargeter_capture(live, bad.data(), bad.size(), untouched.data(), width), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("rotation 2"), std::string::npos) << last_error();
  EXPECT_NE(last_error().find("no length"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_pose_retargeter_capture(live, posed.data(), posed.size(), untouched.data(), width - 1),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("neither TED Expressive"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_pose_retargeter_capture(live, nullptr, posed.size(), untouched.data(), width), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_pose_retargeter_capture(nullptr, posed.data(), posed.size(), untouched.data(), width),
            C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(untouched, std::vector<float>(width, 7.0f));
  c2g2_pose_retargeter_destroy(live);
}

// The mannequin's arms match the generated skeleton's for their shoulders,
// so AUTO copies directions; ON fits the hands and turns the arms.
TEST_F(CApiPlugin, ProportionsSwitchTheHandFit) {
  c2g2_retarget_options o;
  c2g2_retarget_options_init(&o);
  EXPECT_EQ(o.proportions, C2G2_PROPORTIONS_AUTO);
  auto run = [&](const c2g2_retarget_options& options, std::string& report, std::vector<float>& pose) {
    c2g2_clip* clip = nullptr;
    ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, &options, &clip));
    const char* text = nullptr;
    ASSERT_C2G2_OK(c2g2_clip_report(clip, &text));
    report = text;
    pose.assign(size_t(4 * joints_), 0.0f);
    ASSERT_C2G2_OK(c2g2_clip_sample_pose(clip, 1.0, C2G2_PLAYBACK_CLAMP, pose.data(), pose.size(), nullptr, 0));
    c2g2_clip_destroy(clip);
  };
  std::string automatic, on, off, older;
  std::vector<float> automatic_pose, on_pose, off_pose, older_pose;
  run(o, automatic, automatic_pose);
  EXPECT_NE(automatic.find("proportions (auto)"), std::string::npos) << automatic;
  EXPECT_NE(automatic.find("directions copied"), std::string::npos) << automatic;
  o.proportions = C2G2_PROPORTIONS_ON;
  run(o, on, on_pose);
  EXPECT_NE(on.find("hands placed"), std::string::npos) << on;
  EXPECT_NE(on_pose, automatic_pose);
  o.proportions = C2G2_PROPORTIONS_OFF;
  run(o, off, off_pose);
  EXPECT_EQ(off.find("proportions"), std::string::npos) << off;
  EXPECT_EQ(off_pose, automatic_pose);
  // An older program's struct, ending before the field, gets AUTO.
  o.proportions = C2G2_PROPORTIONS_ON;
  o.struct_size = offsetof(c2g2_retarget_options, proportions);
  run(o, older, older_pose);
  EXPECT_NE(older.find("proportions (auto)"), std::string::npos) << older;
  o.struct_size = sizeof o;
  o.proportions = 7;
  c2g2_clip* clip = nullptr;
  EXPECT_EQ(c2g2_retarget(character_, nullptr, motion_, &o, &clip), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("options.proportions is 7"), std::string::npos) << last_error();
  EXPECT_EQ(clip, nullptr);
}

TEST_F(CApiPlugin, ExportsGltfGlbAndBvh) {
  c2g2_clip* clip = nullptr;
  ASSERT_C2G2_OK(c2g2_retarget(character_, nullptr, motion_, nullptr, &clip));
  const char* report = nullptr;
  ASSERT_C2G2_OK(c2g2_clip_report(clip, &report));
  EXPECT_NE(std::string(report).find("leftUpperArm"), std::string::npos) << report;
  const std::string dir = c2g2::test::temp_dir("capi_plugin");
  c2g2_export_options e;
  c2g2_export_options_init(&e);
  e.animation_name = "talking";
  // A live stream's events, given out of order: they are written by time.
  const c2g2_marker markers[3] = {{0.8, "stroke", nullptr}, {0.2, "speech_onset", ""}, {0.5, "cue", "shrug"}};
  e.markers = markers;
  e.marker_count = 3;
  ASSERT_C2G2_OK(c2g2_clip_export_file(clip, (dir + "/hero.glb").c_str(), &e));
  ASSERT_C2G2_OK(c2g2_clip_export_file(clip, (dir + "/hero.gltf").c_str(), nullptr));
  ASSERT_C2G2_OK(c2g2_clip_export_file(clip, (dir + "/hero.BVH").c_str(), nullptr));
  ASSERT_C2G2_OK(c2g2_motion_export_ted_bvh(motion_, (dir + "/ted.bvh").c_str()));
  const std::string glb = read_bytes(dir + "/hero.glb");
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_NE(glb.find("\"talking\""), std::string::npos);
  EXPECT_NE(read_bytes(dir + "/hero.gltf").find("\"c2g2_gestures\""), std::string::npos);
  EXPECT_EQ(read_bytes(dir + "/hero.gltf").find("c2g2_markers"), std::string::npos);  // none given
  const size_t onset = glb.find("\"speech_onset\""), cue = glb.find("\"shrug\""), stroke = glb.find("\"stroke\"");
  ASSERT_NE(glb.find("\"c2g2_markers\""), std::string::npos);
  ASSERT_NE(onset, std::string::npos);
  ASSERT_NE(cue, std::string::npos);
  ASSERT_NE(stroke, std::string::npos);
  EXPECT_LT(onset, cue);
  EXPECT_LT(cue, stroke);
  // Bad markers are refused naming the one at fault, and nothing is written.
  const std::string long_kind(300, 'k');
  const c2g2_marker bad_markers[4] = {{-1.0, "stroke", nullptr}, {NAN, "stroke", nullptr}, {1.0, "", nullptr},
                              {1.0, long_kind.c_str(), nullptr}};
  for (int i = 0; i < 4; ++i) {
    c2g2_export_options b = e;
    b.markers = &bad_markers[i];
    b.marker_count = 1;
    EXPECT_EQ(c2g2_clip_export_file(clip, (dir + "/bad.glb").c_str(), &b), C2G2_INVALID_ARGUMENT) << i;
    EXPECT_NE(std::string(c2g2_last_error_message()).find("options->markers[0]"), std::string::npos)
        << c2g2_last_error_message();
  }
  c2g2_export_options many = e;
  many.marker_count = 100001;
  EXPECT_EQ(c2g2_clip_export_file(clip, (dir + "/bad.glb").c_str(), &many), C2G2_INVALID_ARGUMENT);
  many.markers = nullptr;
  many.marker_count = 2;
  EXPECT_EQ(c2g2_clip_export_file(clip, (dir + "/bad.glb").c_str(), &many), C2G2_INVALID_ARGUMENT);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.glb"));
  // An older, smaller struct exports without markers.
  c2g2_export_options old = e;
  old.struct_size = offsetof(c2g2_export_options, markers);
  ASSERT_C2G2_OK(c2g2_clip_export_file(clip, (dir + "/old.glb").c_str(), &old));
  EXPECT_EQ(read_bytes(dir + "/old.glb").find("c2g2_markers"), std::string::npos);
  EXPECT_EQ(read_bytes(dir + "/hero.BVH").substr(0, 9), "HIERARCHY");
  EXPECT_EQ(read_bytes(dir + "/ted.bvh").substr(0, 9), "HIERARCHY");

  size_t size = 0, written = 0;
  ASSERT_C2G2_OK(c2g2_clip_encode_glb(clip, &e, nullptr, 0, &size));
  EXPECT_EQ(size, glb.size());
  std::string bytes(size, '\0');
  ASSERT_C2G2_OK(c2g2_clip_encode_glb(clip, &e, bytes.data(), bytes.size(), &written));
  EXPECT_EQ(bytes, glb);

  // The exported character loads back with its new animation.
  c2g2_character* back = nullptr;
  ASSERT_C2G2_OK(c2g2_character_load_glb(bytes.data(), bytes.size(), "exported", &back));
  int32_t clips = 0;
  const char* name = nullptr;
  ASSERT_C2G2_OK(c2g2_character_clip_count(back, &clips));
  ASSERT_EQ(clips, 1);
  ASSERT_C2G2_OK(c2g2_character_clip_name(back, 0, &name));
  EXPECT_STREQ(name, "talking");
  c2g2_character_destroy(back);

  const int64_t frames[2] = {0, kFrames - 1};
  ASSERT_C2G2_OK(c2g2_clip_export_preview_png(clip, (dir + "/preview.png").c_str(), frames, 2));
  ASSERT_C2G2_OK(c2g2_clip_export_preview_png(clip, (dir + "/preview4.png").c_str(), nullptr, 0));
  EXPECT_EQ(read_bytes(dir + "/preview.png").substr(1, 3), "PNG");
  EXPECT_GT(read_bytes(dir + "/preview4.png").size(), read_bytes(dir + "/preview.png").size()) << "four tiles, not two";
  const int64_t bad[1] = {kFrames};
  EXPECT_EQ(c2g2_clip_export_preview_png(clip, (dir + "/bad.png").c_str(), bad, 1), C2G2_INVALID_ARGUMENT);

  EXPECT_EQ(c2g2_clip_export_file(clip, (dir + "/hero.fbx").c_str(), nullptr), C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("hero.fbx"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_clip_export_file(clip, "/nonexistent/dir/hero.glb", nullptr), C2G2_IO);
  c2g2_clip_destroy(clip);
}

TEST_F(CApiPlugin, BadCharactersAndHandlesAreRefused) {
  c2g2_character* never = nullptr;
  EXPECT_EQ(c2g2_character_load_file("/nonexistent/hero.glb", &never), C2G2_IO);
  EXPECT_NE(last_error().find("/nonexistent/hero.glb"), std::string::npos) << last_error();
  EXPECT_EQ(c2g2_character_load_glb("glTF\x02\0\0\0", 8, "truncated.glb", &never), C2G2_PARSE);
  EXPECT_NE(last_error().find("truncated.glb"), std::string::npos) << last_error();
  EXPECT_EQ(never, nullptr);
  c2g2_clip* clip = nullptr;
  EXPECT_EQ(c2g2_retarget(nullptr, nullptr, motion_, nullptr, &clip), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_retarget(character_, nullptr, nullptr, nullptr, &clip), C2G2_INVALID_ARGUMENT);
  EXPECT_EQ(c2g2_retarget(reinterpret_cast<c2g2_character*>(motion_), nullptr, motion_, nullptr, &clip),
            C2G2_INVALID_ARGUMENT);
  EXPECT_NE(last_error().find("c2g2_character"), std::string::npos) << last_error();
  EXPECT_EQ(clip, nullptr);
  c2g2_clip_destroy(nullptr);
  c2g2_character_destroy(nullptr);
  c2g2_retarget_map_destroy(nullptr);
  c2g2_retarget_options_init(nullptr);
  c2g2_export_options_init(nullptr);
  c2g2_character_load_options_init(nullptr);
}

}  // namespace
