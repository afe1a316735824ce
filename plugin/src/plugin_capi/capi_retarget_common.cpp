#include "plugin_capi/capi_retarget_common.h"

#include <string>

#include "capi/capi_structs.h"
#include "core/error.h"
#include "gltf/gltf_clip.h"

namespace c2g2::capi {

c2g2_retarget_options retarget_options_from(const c2g2_retarget_options* given) {
  c2g2_retarget_options o;
  c2g2_retarget_options_init(&o);
  return given ? read_struct(*given, o, C2G2_STRUCT_RETARGET_OPTIONS, "options") : o;
}

RetargetOptions retarget_options_for(const GltfCharacter& character, const BoundRetargetMap& map,
                                     const c2g2_retarget_options& options) {
  RetargetOptions ro;
  ro.mask = options.mask ? options.mask : "full";
  ro.weight = options.weight;
  if (options.base_clip) ro.base_clip = &find_clip(character.clips, options.base_clip, character.label);
  if (options.body_correction) ro.body = fit_body_capsules(character, map);
  switch (options.proportions) {
    case C2G2_PROPORTIONS_OFF: ro.proportions = ProportionMode::kOff; break;
    case C2G2_PROPORTIONS_AUTO: ro.proportions = ProportionMode::kAuto; break;
    case C2G2_PROPORTIONS_ON: ro.proportions = ProportionMode::kOn; break;
    default:
      fail(ErrorCode::kInvalidArgument, "options.proportions is " + std::to_string(options.proportions) +
                                            "; expected C2G2_PROPORTIONS_AUTO (0), _OFF (1) or _ON (2)");
  }
  return ro;
}

void check_pose_buffers(size_t joints, size_t rotations_capacity, const float* translations,
                        size_t translations_capacity) {
  if (rotations_capacity < 4 * joints)
    fail(ErrorCode::kInvalidArgument, "rotations needs " + std::to_string(4 * joints) +
                                          " floats (joints × 4), capacity is " + std::to_string(rotations_capacity));
  if (translations && translations_capacity < 3 * joints)
    fail(ErrorCode::kInvalidArgument, "translations needs " + std::to_string(3 * joints) +
                                          " floats (joints × 3), capacity is " + std::to_string(translations_capacity));
}

void write_joint_pose(size_t j, const glm::dquat& rotation, const glm::dvec3& translation, float* rotations,
                      float* translations) {
  rotations[4 * j + 0] = float(rotation.x);
  rotations[4 * j + 1] = float(rotation.y);
  rotations[4 * j + 2] = float(rotation.z);
  rotations[4 * j + 3] = float(rotation.w);
  if (!translations) return;
  translations[3 * j + 0] = float(translation.x);
  translations[3 * j + 1] = float(translation.y);
  translations[3 * j + 2] = float(translation.z);
}

}  // namespace c2g2::capi
