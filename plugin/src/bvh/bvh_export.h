// BVH export, read back by common tools (Blender, MotionBuilder) and by the
// SDK's own reader (sdk/offline/mocap/bvh_reader.h): centimetres, y up, the
// character facing +z; rotation channels "Zrotation Xrotation Yrotation"
// (R = Rz · Rx · Ry, degrees), unwrapped so no channel jumps by 360°.
//
// encode_ted_bvh: the generated TED skeleton itself. A TED joint with several
// bones (neck, nose, wrists) gets one BVH joint per bone, all at that joint,
// so every bone keeps its own generated direction; a joint with one bone
// keeps its TED name. Rest pose: the skeleton's mean pose directions; bone
// lengths: the motion's mean length of each bone (× multiplier for real
// length), so directions are exact and positions follow up to the small
// length changes of the decoded vectors.
// encode_character_bvh: the retargeted character skeleton (one root), with
// its rest offsets (uniform scales applied) and local rotations.
#pragma once

#include <string>

#include "character/character_skeleton.h"
#include "motion/motion.h"
#include "retarget/retarget_result.h"

namespace c2g2 {

std::string encode_ted_bvh(const Motion& motion, double real_length_multiplier = 1.0);
// Throws kInvalidArgument when the skeleton has more than one root.
std::string encode_character_bvh(const CharacterSkeleton& skeleton, const RetargetResult& result, double metres_per_unit);

}  // namespace c2g2
