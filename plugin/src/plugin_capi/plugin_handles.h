// The plugin handles of plugin/include/c2g2/c2g2_plugin.h over the
// retargeting and glTF code, with the tags require_handle() checks.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "c2g2/c2g2_plugin.h"
#include "gltf/gltf_character.h"
#include "retarget/map_detection.h"
#include "retarget/retarget_map.h"
#include "retarget/retarget_result.h"
#include "retarget/retargeter.h"

struct c2g2_character {
  static constexpr uint32_t kTag = 0x63686172;  // "char"
  static constexpr const char* kTypeName = "c2g2_character";
  uint32_t tag = kTag;
  std::shared_ptr<const c2g2::GltfCharacter> character;
};

struct c2g2_retarget_map {
  static constexpr uint32_t kTag = 0x6d617073;  // "maps"
  static constexpr const char* kTypeName = "c2g2_retarget_map";
  uint32_t tag = kTag;
  c2g2::RetargetMap map;
};

struct c2g2_clip {
  static constexpr uint32_t kTag = 0x636c6970;  // "clip"
  static constexpr const char* kTypeName = "c2g2_clip";
  uint32_t tag = kTag;
  std::shared_ptr<const c2g2::GltfCharacter> character;
  c2g2::BoundRetargetMap map;
  c2g2::RetargetResult result;
  std::string report;
};

struct c2g2_pose_retargeter {
  static constexpr uint32_t kTag = 0x706f7365;  // "pose"
  static constexpr const char* kTypeName = "c2g2_pose_retargeter";
  uint32_t tag = kTag;
  std::shared_ptr<const c2g2::GltfCharacter> character;
  c2g2::BoundRetargetMap map;
  c2g2::RetargetOptions options;  // its base clip is the character's
  std::vector<glm::dquat> last;   // the rotations it gave last, per joint; empty before the first
};
