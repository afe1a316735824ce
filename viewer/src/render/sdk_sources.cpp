#include "render/sdk_sources.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace c2g2::viewer {

namespace {

void check(c2g2_status status, const char* call) {
  if (status != C2G2_OK) {
    throw std::runtime_error(std::string(call) + " failed (" + c2g2_status_string(status) +
                             "): " + c2g2_last_error_message());
  }
}

}  // namespace

std::vector<std::string> character_joint_names(const c2g2_character* character) {
  std::int32_t count = 0;
  check(c2g2_character_joint_count(character, &count), "c2g2_character_joint_count");
  std::vector<std::string> names;
  names.reserve(count);
  for (std::int32_t joint = 0; joint < count; ++joint) {
    const char* name = nullptr;
    check(c2g2_character_joint_name(character, joint, &name), "c2g2_character_joint_name");
    names.emplace_back(name);
  }
  return names;
}

CharacterPose sample_clip_pose(const c2g2_clip* clip, double time_s, std::int32_t playback) {
  std::int32_t joints = 0;
  check(c2g2_clip_joint_count(clip, &joints), "c2g2_clip_joint_count");
  CharacterPose pose;
  pose.rotations.resize(static_cast<std::size_t>(joints) * 4);
  pose.translations.resize(static_cast<std::size_t>(joints) * 3);
  check(c2g2_clip_sample_pose(clip, time_s, playback, pose.rotations.data(), pose.rotations.size(),
                              pose.translations.data(), pose.translations.size()),
        "c2g2_clip_sample_pose");
  return pose;
}

StickFigureMotion stick_figure_motion(const c2g2_motion* motion) {
  StickFigureMotion result;
  const char* skeleton = nullptr;
  check(c2g2_motion_skeleton(motion, &skeleton), "c2g2_motion_skeleton");
  result.skeleton = skeleton;
  std::int32_t representation = 0;
  check(c2g2_motion_representation(motion, &representation), "c2g2_motion_representation");
  result.real_length = representation == C2G2_REPRESENTATION_REAL_LENGTH;
  check(c2g2_motion_fps(motion, &result.fps), "c2g2_motion_fps");
  check(c2g2_motion_frame_count(motion, &result.frame_count), "c2g2_motion_frame_count");
  check(c2g2_motion_joint_count(motion, &result.joint_count), "c2g2_motion_joint_count");
  size_t written = 0;
  check(c2g2_motion_copy_joint_positions(motion, nullptr, 0, &written), "c2g2_motion_copy_joint_positions");
  result.positions.resize(written);
  check(c2g2_motion_copy_joint_positions(motion, result.positions.data(), result.positions.size(), &written),
        "c2g2_motion_copy_joint_positions");
  check(c2g2_motion_joint_parents(motion, nullptr, 0, &written), "c2g2_motion_joint_parents");
  std::vector<std::int32_t> parents(written);
  check(c2g2_motion_joint_parents(motion, parents.data(), parents.size(), &written), "c2g2_motion_joint_parents");
  result.parents.assign(parents.begin(), parents.end());
  for (std::size_t joint = 0; joint < result.parents.size(); ++joint) {
    const int parent = result.parents[joint];
    if (parent < -1 || parent >= static_cast<int>(result.parents.size()) || parent == static_cast<int>(joint)) {
      throw std::runtime_error("c2g2_motion_joint_parents: joint " + std::to_string(joint) + " has parent " +
                               std::to_string(parent) + " of " + std::to_string(result.parents.size()) + " joints");
    }
  }
  return result;
}

namespace {

// A C ABI call that writes bytes, asked for the size first.
template <typename Encode>
std::vector<std::uint8_t> encoded_bytes(Encode encode, const char* call) {
  size_t size = 0;
  check(encode(nullptr, 0, &size), call);
  std::vector<std::uint8_t> bytes(size);
  check(encode(bytes.data(), bytes.size(), &size), call);
  bytes.resize(size);
  return bytes;
}

}  // namespace

std::vector<std::uint8_t> encode_clip_glb(const c2g2_clip* clip) {
  return encoded_bytes([clip](void* dst, size_t capacity, size_t* written) {
    return c2g2_clip_encode_glb(clip, nullptr, dst, capacity, written);
  }, "c2g2_clip_encode_glb");
}

std::vector<c2g2_body_capsule> character_body_capsules(const c2g2_character* character) {
  size_t count = 0;
  check(c2g2_character_body_capsules(character, nullptr, nullptr, 0, &count), "c2g2_character_body_capsules");
  std::vector<c2g2_body_capsule> capsules(count);
  check(c2g2_character_body_capsules(character, nullptr, capsules.data(), capsules.size(), &count),
        "c2g2_character_body_capsules");
  capsules.resize(count);
  return capsules;
}

std::string map_detection_summary(const c2g2_character* character) {
  c2g2_retarget_map* map = nullptr;
  check(c2g2_retarget_map_detect(character, &map), "c2g2_retarget_map_detect");
  std::unique_ptr<c2g2_retarget_map, void (*)(c2g2_retarget_map*)> owned(map, c2g2_retarget_map_destroy);
  size_t size = 0;
  check(c2g2_retarget_map_detection_report(map, nullptr, 0, &size), "c2g2_retarget_map_detection_report");
  std::string text(size, '\0');
  check(c2g2_retarget_map_detection_report(map, text.data(), text.size(), &size), "c2g2_retarget_map_detection_report");
  text.resize(size);
  const nlohmann::json report = nlohmann::json::parse(text.c_str());
  const nlohmann::json& counts = report.at("counts");
  const int bones = counts.value("both", 0) + counts.value("structure", 0) + counts.value("name", 0);
  char line[96];
  std::snprintf(line, sizeof line, "Map: detected, %d bones, confidence %.2f", bones, report.value("confidence", 0.0));
  return line;
}

std::vector<std::uint8_t> encode_character_glb(const c2g2_character* character) {
  return encoded_bytes([character](void* dst, size_t capacity, size_t* written) {
    return c2g2_character_encode_glb(character, dst, capacity, written);
  }, "c2g2_character_encode_glb");
}

}  // namespace c2g2::viewer
