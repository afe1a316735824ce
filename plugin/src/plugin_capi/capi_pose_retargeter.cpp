// c2g2_pose_retargeter_*: one pose at a time onto a character, for a game
// thread playing a live stream.
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "c2g2/c2g2_plugin.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "plugin_capi/capi_retarget_common.h"
#include "plugin_capi/plugin_handles.h"
#include "retarget/pose_capture.h"
#include "retarget/pose_layering.h"
#include "retarget/retargeter.h"
#include "retarget/source_drivers.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

// The skeleton whose poses are `count` floats.
SkeletonKind skeleton_of(size_t count) {
  for (const SkeletonKind kind : {SkeletonKind::kTedExpressive, SkeletonKind::kTedGesture})
    if (count == size_t(skeleton_spec(kind).dir_vec_width())) return kind;
  fail(ErrorCode::kInvalidArgument, "a pose of " + std::to_string(count) + " floats is neither TED Expressive's (" +
                                        std::to_string(skeleton_spec(SkeletonKind::kTedExpressive).dir_vec_width()) +
                                        ") nor TED Gesture's (" +
                                        std::to_string(skeleton_spec(SkeletonKind::kTedGesture).dir_vec_width()) + ")");
}

// One pose (count floats of unit directions) on the retargeter's character.
RetargetResult retarget_pose(const c2g2_pose_retargeter& r, const float* unit_dirs, size_t count) {
  Motion pose;
  pose.skeleton = skeleton_of(count);
  pose.representation = DirRepresentation::kUnit;
  pose.frames = 1;
  pose.dirs.assign(unit_dirs, unit_dirs + count);
  check_retargetable(pose, "pose");
  return retarget(source_drivers(pose), r.character->skeleton, r.map, r.options);
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_pose_retargeter_create(const c2g2_character* character, const c2g2_retarget_map* map,
                                                 const c2g2_retarget_options* options,
                                                 c2g2_pose_retargeter** out_retargeter) {
  return guarded("c2g2_pose_retargeter_create", [&] {
    require_handle(character, "character");
    if (map) require_handle(map, "map");
    require(out_retargeter, "out_retargeter");
    const GltfCharacter& ch = *character->character;
    const c2g2_retarget_options o = retarget_options_from(options);
    auto r = std::make_unique<c2g2_pose_retargeter>();
    r->character = character->character;
    r->map = bind_retarget_map(map ? map->map : detect_retarget_map(ch.skeleton), ch.skeleton, &ch.document.json,
                               ch.label);
    r->options = retarget_options_for(ch, r->map, o);
    // The mean pose once, so that a bad mask or weight is refused here, not on the game thread.
    const std::vector<float>& mean = skeleton_spec(SkeletonKind::kTedExpressive).mean_dir_vec;
    retarget_pose(*r, mean.data(), mean.size());
    *out_retargeter = r.release();
  });
}

C2G2_API void c2g2_pose_retargeter_destroy(c2g2_pose_retargeter* retargeter) { destroy_handle(retargeter); }

C2G2_API c2g2_status c2g2_pose_retargeter_joint_count(const c2g2_pose_retargeter* retargeter, int32_t* out_joints) {
  return get_property("c2g2_pose_retargeter_joint_count", retargeter, "retargeter", out_joints,
                      [](const c2g2_pose_retargeter& r) { return int32_t(r.character->skeleton.joint_count()); });
}

C2G2_API c2g2_status c2g2_pose_retargeter_apply(c2g2_pose_retargeter* retargeter, const float* unit_dirs,
                                                size_t count, float* rotations, size_t rotations_capacity,
                                                float* translations, size_t translations_capacity) {
  return guarded("c2g2_pose_retargeter_apply", [&] {
    c2g2_pose_retargeter& r = *require_handle(retargeter, "retargeter");
    require(unit_dirs, "unit_dirs");
    require(rotations, "rotations");
    const size_t joints = size_t(r.character->skeleton.joint_count());
    check_pose_buffers(joints, rotations_capacity, translations, translations_capacity);
    RetargetResult result = retarget_pose(r, unit_dirs, count);
    make_continuous(result.rotations, 1, int(joints), r.last.empty() ? nullptr : &r.last);
    r.last = result.rotations;
    for (size_t j = 0; j < joints; ++j)
      write_joint_pose(j, result.rotation(0, int(j)), result.translation(0, int(j)), rotations, translations);
  });
}

C2G2_API c2g2_status c2g2_pose_retargeter_capture(const c2g2_pose_retargeter* retargeter, const float* rotations,
                                                  size_t rotations_count, float* unit_dirs, size_t count) {
  return guarded("c2g2_pose_retargeter_capture", [&] {
    const c2g2_pose_retargeter& r = *require_handle(retargeter, "retargeter");
    require(rotations, "rotations");
    require(unit_dirs, "unit_dirs");
    const SkeletonKind kind = skeleton_of(count);
    const size_t joints = size_t(r.character->skeleton.joint_count());
    if (rotations_count != 4 * joints)
      fail(ErrorCode::kInvalidArgument, "rotations has " + std::to_string(rotations_count) + " floats; " +
                                            r.character->label + " has " + std::to_string(joints) +
                                            " joints, so 4 x " + std::to_string(joints) + " were expected");
    std::vector<glm::dquat> local(joints);
    for (size_t j = 0; j < joints; ++j) {
      const float* q = rotations + 4 * j;
      const glm::dquat value(q[3], q[0], q[1], q[2]);
      const double length = glm::length(value);
      if (!std::isfinite(length) || length < 1e-6)
        fail(ErrorCode::kInvalidArgument, "rotation " + std::to_string(j) + " (joint '" +
                                              r.character->skeleton.joints[j].name + "') is " +
                                              (std::isfinite(length) ? "of no length" : "not finite"));
      local[j] = value / length;
    }
    const std::vector<float> dirs = capture_pose(r.character->skeleton, r.map, kind, local);
    std::copy(dirs.begin(), dirs.end(), unit_dirs);
  });
}

}  // extern "C"
