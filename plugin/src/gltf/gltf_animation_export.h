// Adds a retargeted take to a glTF document as one animation: a shared time
// accessor (0, 1/fps, ...; with min/max), LINEAR rotation channels of
// normalised, hemisphere-continuous quaternions for every animated joint, and
// translation channels where a base clip moved a joint. Everything already in
// the document is left as it is, except that an animated node stored as a
// matrix is rewritten as the equivalent translation/rotation/scale (glTF does
// not allow animating a matrix node). Markers go into the animation's extras.
#pragma once

#include <string>
#include <vector>

#include "character/character_skeleton.h"
#include "gltf/gltf_document.h"
#include "retarget/retarget_result.h"

namespace c2g2 {

struct TimelineMarker {
  double time_s = 0.0;
  std::string kind;   // "speech_onset", "stroke", ...
  std::string label;  // free text, may be empty
};

// Orders markers by time, those at the same time as they were given.
void sort_markers_by_time(std::vector<TimelineMarker>& markers);

struct AnimationExportOptions {
  std::string name = "c2g2_gestures";
  std::vector<TimelineMarker> markers;
};

// Returns the new animation's index. Throws kInvalidArgument when the result
// does not fit the skeleton or a joint has no glTF node.
int add_animation(GltfDocument& doc, const CharacterSkeleton& skeleton, const RetargetResult& result,
                  const AnimationExportOptions& options = {});

}  // namespace c2g2
