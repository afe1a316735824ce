// What the renderer reads from the SDK (public C ABI only): a character's
// joint names, a clip's pose at a time, a motion's joints, a clip or a
// character as .glb.
// Every function throws std::runtime_error with the SDK's last error message.
#ifndef C2G2_VIEWER_RENDER_SDK_SOURCES_H
#define C2G2_VIEWER_RENDER_SDK_SOURCES_H

#include <c2g2/c2g2.h>
#include <c2g2/c2g2_plugin.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/character_pose.h"
#include "render/stick_figure.h"

namespace c2g2::viewer {

// c2g2_character_joint_name for every joint, in the character's order.
std::vector<std::string> character_joint_names(const c2g2_character* character);

// c2g2_clip_sample_pose at `time_s` (C2G2_PLAYBACK_CLAMP or _LOOP).
CharacterPose sample_clip_pose(const c2g2_clip* clip, double time_s, std::int32_t playback = C2G2_PLAYBACK_CLAMP);

// Every frame's joint positions and the joint parents of a generated motion.
StickFigureMotion stick_figure_motion(const c2g2_motion* motion);

// c2g2_clip_encode_glb: the clip's character (mesh included) with the clip,
// ready for CharacterModel::load_glb.
std::vector<std::uint8_t> encode_clip_glb(const c2g2_clip* clip);

// c2g2_character_body_capsules with the detected map.
std::vector<c2g2_body_capsule> character_body_capsules(const c2g2_character* character);

// What detecting the character's map found: "Map: detected, 52 bones,
// confidence 0.99".
std::string map_detection_summary(const c2g2_character* character);

// c2g2_character_encode_glb: the character as loaded, for
// CharacterModel::load_glb (the built-in mannequin has no file to read).
std::vector<std::uint8_t> encode_character_glb(const c2g2_character* character);

}  // namespace c2g2::viewer

#endif  // C2G2_VIEWER_RENDER_SDK_SOURCES_H
