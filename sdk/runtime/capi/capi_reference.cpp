#include "capi/capi_reference.h"

#include <string>

#include "capi/capi_guard.h"
#include "core/error.h"

namespace c2g2::capi {

SpeakerProfile reference_from_floats(const GestureModel& model, const float* bone_vectors, size_t count) {
  require(bone_vectors, "bone_vectors");
  const int64_t pose_dim = model.manifest().pose_dim;
  if (count > size_t(pose_dim))
    fail(ErrorCode::kInvalidArgument, "count " + std::to_string(count) + " is more than one frame of " +
                                          std::to_string(pose_dim) + " real-length bone vector floats");
  SpeakerProfile profile;
  profile.name = "reference";
  profile.skeleton = model.skeleton();
  profile.bone_vectors.assign(bone_vectors, bone_vectors + count);
  return profile;
}

SpeakerProfile reference_from_file(const char* path, int64_t frame) {
  require(path, "path");
  SpeakerProfile profile = read_speaker_reference(path, frame);
  profile.name = path;
  return profile;
}

}  // namespace c2g2::capi
