#include "document/generation_job.h"

#include <stdexcept>

namespace c2g2::viewer {
namespace {

GenerationJob job_for(const Document& document, const SamplerSettings& settings, const CharacterHandle& character,
                      int32_t threads) {
  const DocumentData& data = document.data();
  if (data.audio_path.empty() || data.take_shape.frames < 1)
    throw std::runtime_error("cannot generate: open a speech file first");
  if (data.speaker.kind == SpeakerChoice::Kind::kCharacterBones && !character)
    throw std::runtime_error("cannot generate with the character's bone lengths: no character is loaded");
  GenerationJob job;
  job.audio_path = data.audio_path;
  job.expected_frames = data.take_shape.frames;
  job.settings = settings;
  job.threads = threads;
  job.pins = data.pins;
  job.pin_radius = data.pin_radius;
  job.speaker = data.speaker;
  job.character = character;
  return job;
}

}  // namespace

GenerationJob make_generate_job(const Document& document, const SamplerSettings& settings,
                                const CharacterHandle& character, int32_t threads) {
  GenerationJob job = job_for(document, settings, character, threads);
  job.take_name = document.unused_take_name("Take");
  return job;
}

GenerationJob make_inbetween_job(const Document& document, TakeId source, int64_t begin, int64_t end,
                                 const SamplerSettings& settings, const CharacterHandle& character, int32_t threads) {
  GenerationJob job = job_for(document, settings, character, threads);
  const Take& take = document.take(source);
  if (begin < 0 || begin >= end || end > document.data().take_shape.frames)
    throw std::runtime_error("cannot in-between frames [" + std::to_string(begin) + ", " + std::to_string(end) +
                             "): not an interval inside the take's " +
                             std::to_string(document.data().take_shape.frames) + " frames");
  job.kind = GenerationJob::Kind::kInbetween;
  job.take_name = document.unused_take_name(take.name + " in-between");
  job.source_take = source;
  job.source_unit = take.unit;
  job.begin = begin;
  job.end = end;
  return job;
}

}  // namespace c2g2::viewer
