// A character's own bone lengths as a speaker reference for the speaker
// decoder: one real-length frame of a TED skeleton, each bone along the
// skeleton's mean-pose direction and as long as the character's matching
// rest-pose segment (found through the retarget map).
#pragma once

#include <vector>

#include "character/character_skeleton.h"
#include "motion/skeleton.h"
#include "retarget/map_detection.h"

namespace c2g2 {

// Bones with no counterpart in the character (nose, eyes, ears, missing
// fingers) keep the skeleton's reconstruction proportions (spec §2.2), scaled
// by the character's size relative to them. `normalize` scales the whole
// frame so its summed length equals the reconstruction lengths' sum;
// otherwise lengths are in the character's scene units. `mean_dir_vec` is
// the model's mean pose (pose_dim values).
std::vector<float> character_speaker_reference(const CharacterSkeleton& skeleton, const BoundRetargetMap& map,
                                               const SkeletonSpec& spec, const std::vector<float>& mean_dir_vec,
                                               bool normalize);

}  // namespace c2g2
