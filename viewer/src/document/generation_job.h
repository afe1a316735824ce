// What the generation worker is asked to do and what it hands back. A job is
// a self-contained copy (motions are shared immutable handles), so the
// document may change while the job runs.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "document/document.h"

namespace c2g2::viewer {

struct GenerationJob {
  enum class Kind { kGenerate, kInbetween };
  Kind kind = Kind::kGenerate;
  std::string audio_path;       // the speech; the worker decodes it once per file
  int64_t expected_frames = 0;  // the document's take length; 0: not checked
  SamplerSettings settings;
  int32_t threads = 1;  // c2g2_run_options::threads: 0 = all cores
  std::map<int64_t, Pose> pins;
  int64_t pin_radius = 0;  // 0: the model's default
  SpeakerChoice speaker;
  CharacterHandle character;  // whose bone lengths, for SpeakerChoice::Kind::kCharacterBones
  std::string take_name;      // the name the new take gets
  // kInbetween: frames [begin, end) of `source_unit` (take `source_take`) are regenerated.
  TakeId source_take = kNoTake;
  MotionHandle source_unit;
  int64_t begin = 0;
  int64_t end = 0;
};

// A new take of the document's speech with its pins and speaker choice.
// Throws std::runtime_error when the document has no speech yet, or the
// speaker is the character's bones and `character` is empty.
GenerationJob make_generate_job(const Document& document, const SamplerSettings& settings,
                                const CharacterHandle& character, int32_t threads);
// Take `source` with frames [begin, end) regenerated. Throws also for an
// unknown take or an interval outside it.
GenerationJob make_inbetween_job(const Document& document, TakeId source, int64_t begin, int64_t end,
                                 const SamplerSettings& settings, const CharacterHandle& character, int32_t threads);

struct GenerationResult {
  enum class Status { kFinished, kFailed, kCancelled };
  Status status = Status::kFailed;
  // kFinished: the new take (id kNoTake: Document::add_take numbers it), with
  // the job's name, settings and origin.
  Take take;
  std::string error;  // kFailed: what went wrong
};

}  // namespace c2g2::viewer
