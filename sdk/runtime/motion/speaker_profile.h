// A speaker profile: one frame of real-length bone vectors (in the skeleton's
// bone order) that conditions the speaker-related decoder on a speaker's
// proportions. Made from a frame of a real-length motion or from a character
// skeleton's bones; saved as JSON (assets_schema/speaker.schema.json).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/motion.h"

namespace c2g2 {

struct SpeakerProfile {
  static constexpr const char* kFormat = "c2g2-speaker";
  static constexpr int kFormatVersion = 1;

  std::string name;
  SkeletonKind skeleton = SkeletonKind::kTedExpressive;
  std::vector<float> bone_vectors;  // bones × 3, parent → child, real length in metres

  // Describes the first unusable size or value (wrong count, NaN/Inf, a bone
  // shorter than kMinBoneVectorLength or longer than kMaxBoneLength,
  // core/limits.h), or nothing.
  std::optional<std::string> first_problem() const;
  // Throws kInvalidArgument "<label>: <problem>".
  void validate(const std::string& label) const;
};

// Frame `frame` of a real-length motion.
SpeakerProfile speaker_from_motion(const Motion& motion, int64_t frame, const std::string& label);

std::string encode_speaker_profile(const SpeakerProfile& profile);
SpeakerProfile decode_speaker_profile(const std::string& json_text, const std::string& label);
void write_speaker_profile(const std::string& path, const SpeakerProfile& profile);
SpeakerProfile read_speaker_profile(const std::string& path);

// A speaker reference from a file: a speaker profile (.json with format
// "c2g2-speaker") or a real-length motion file (.json / .c2m), whose frame
// `frame` is used.
SpeakerProfile read_speaker_reference(const std::string& path, int64_t frame);

}  // namespace c2g2
