// Direction-vector motion → local joint rotations of a character skeleton.
//
// Every driven bone is aimed so that its world direction (joint → the next
// mapped joint) equals the generated bone direction in the character frame:
//   * swing: the smallest rotation from the direction the parent hands down
//     to the generated one (so elbows and fingers bend, never flip);
//   * twist about the bone from a secondary direction (TwistSource), or the
//     inherited twist kept;
//   * the spine's rotation is spread evenly over spine, chest and upperChest;
//   * the head turns with the face (nose, eyes, ears) relative to the TED
//     mean pose, which is taken to match the character's rest pose; the neck
//     takes half of that turn;
//   * distal finger joints curl with two thirds of the intermediate's bend.
// Rest-pose alignment is implicit: the aim starts from the character's own
// rest (or base-clip) pose, T-pose, A-pose or other.
//
// The pose is built on a base pose (the rest pose, or a clip of the character
// sampled at each frame, looped), whose hips also carry the character frame,
// so gestures ride on locomotion; a mask then keeps the base on bones outside
// it and blends `weight` of the generated local rotations in on bones inside.
// On a character whose arms are shorter or longer for its shoulders than the
// generated skeleton's, the hands are then placed by the gesture's positions
// rather than its directions (proportion_fit.h), before the weight blends the
// pose in and before the body correction.
// Quaternions come out normalised and hemisphere-continuous per joint.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "retarget/body_capsules.h"
#include "gltf/gltf_clip.h"
#include "retarget/map_detection.h"
#include "retarget/proportion_fit.h"
#include "retarget/retarget_result.h"
#include "retarget/source_drivers.h"

namespace c2g2 {

struct RetargetOptions {
  std::string mask = "full";        // see mask_bones()
  double weight = 1.0;              // [0, 1]
  const GltfClip* base_clip = nullptr;  // nullptr: the rest pose
  // The body to keep the hands and forearms out of (body_correction.h);
  // nullopt: directions only.
  std::optional<BodyCapsules> body;
  ProportionMode proportions = ProportionMode::kAuto;  // proportion_fit.h
};

// Throws kInvalidArgument for an unknown mask or a weight outside [0, 1].
RetargetResult retarget(const SourceDrivers& source, const CharacterSkeleton& skeleton, const BoundRetargetMap& map,
                        const RetargetOptions& options = {});

}  // namespace c2g2
