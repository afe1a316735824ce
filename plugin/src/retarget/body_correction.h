// Keeps the hands and forearms out of the body: where a retargeted frame puts
// an arm's forearm or hand capsule into the torso, the head or the other
// arm, the upper arm turns about the shoulder by the least angle that clears
// it (the elbow, wrist and fingers keep their local rotations). The turn is
// planned per frame, then spread over the frames around a contact, so the arm
// eases out of the body's way and back instead of snapping; a frame that the
// eased turns leave in the body still gets the turn it needs on its own.
#pragma once

#include "character/character_skeleton.h"
#include "retarget/body_capsules.h"
#include "retarget/retarget_result.h"

namespace c2g2 {


// The deepest overlap of either arm's forearm or hand with the torso or the
// head in one frame of `result` (what the report counts).
double body_overlap_depth(const CharacterSkeleton& skeleton, const BodyCapsules& body, const RetargetResult& result,
                          int64_t frame);

BodyCorrectionReport correct_body_overlaps(const CharacterSkeleton& skeleton, const BodyCapsules& body,
                                           RetargetResult& result);

}  // namespace c2g2
