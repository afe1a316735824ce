// A character's pose → the TED direction vectors that retarget back onto it:
// the retargeter read backwards, for pinning a pose an animator made (or a
// game's current pose) as a keyframe of a take or a live stream.
//
// Every driven bone gives its driver (its segment's direction, undoing the
// character frame and the map's rest correction; the spine's top and the
// palms their twist references), the head gives the face's turn from the
// mean pose. The TED bones that are drivers take them; the others follow the
// nearest driven part: the metacarpals the hand's frame, the face's bones the
// head's turn. What the character cannot show (fingers it lacks, its legs)
// keeps the TED mean pose. Retargeting the result gives back the pose's
// driven rotations (distal finger joints follow their intermediates, as
// retargeting makes them do).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "character/character_skeleton.h"
#include "motion/skeleton.h"
#include "retarget/map_detection.h"

namespace c2g2 {

// `rotations`: one local rotation per joint, normalised (directions do not
// depend on translations). Returns the `ted` skeleton's dir_vec_width()
// floats, unit vectors in TED axes.
std::vector<float> capture_pose(const CharacterSkeleton& skeleton, const BoundRetargetMap& map, SkeletonKind ted,
                                const std::vector<glm::dquat>& rotations);

}  // namespace c2g2
