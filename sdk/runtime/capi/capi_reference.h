// Speaker references from the C ABI's arguments, as the session's and the
// stream's c2g2_*_set_reference* take them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/gesture_engine.h"
#include "motion/speaker_profile.h"

namespace c2g2::capi {

// `count` floats at `bone_vectors` (NULL refused) as a speaker of the model's
// skeleton; more than one frame (pose_dim floats) is refused before any is read.
SpeakerProfile reference_from_floats(const GestureModel& model, const float* bone_vectors, size_t count);
// A speaker profile or a real-length motion file (NULL refused), named by its path.
SpeakerProfile reference_from_file(const char* path, int64_t frame);

}  // namespace c2g2::capi
