// What c2g2_retarget and c2g2_pose_retargeter_* share: the options a caller
// passed, and the pose buffers a caller fills.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include <cstddef>

#include "c2g2/c2g2_plugin.h"
#include "gltf/gltf_character.h"
#include "retarget/retargeter.h"

namespace c2g2::capi {

// Options a caller passed (of any size this library takes: the fields an
// older struct lacks keep their defaults); the defaults without options.
c2g2_retarget_options retarget_options_from(const c2g2_retarget_options* given);
// The retargeter's options, the base clip found in the character (kInvalidArgument naming it otherwise).
// `map`: the map bound to the character, for fitting its body (body_correction).
RetargetOptions retarget_options_for(const GltfCharacter& character, const BoundRetargetMap& map,
                                     const c2g2_retarget_options& options);

// kInvalidArgument unless `rotations` holds joints × 4 floats and
// `translations`, when given, joints × 3.
void check_pose_buffers(size_t joints, size_t rotations_capacity, const float* translations,
                        size_t translations_capacity);
// Joint j's rotation (x, y, z, w) and, where `translations` is not null, its translation.
void write_joint_pose(size_t j, const glm::dquat& rotation, const glm::dvec3& translation, float* rotations,
                      float* translations);

}  // namespace c2g2::capi
