#include "document/session_configuration.h"

#include <vector>

#include "document/run_precision.h"

namespace c2g2::viewer {
namespace {

void set_speaker_reference(c2g2_session* session, const c2g2_model* model, const GenerationJob& job) {
  const SpeakerChoice& speaker = job.speaker;
  switch (speaker.kind) {
    case SpeakerChoice::Kind::kNone:
      check(c2g2_session_set_reference(session, nullptr, 0), "turning real-length output off");
      return;
    case SpeakerChoice::Kind::kCharacterBones: {
      const std::string what = "using the character's bone lengths as the speaker";
      size_t count = 0;
      check(c2g2_character_speaker_reference(job.character.get(), nullptr, model, 1, nullptr, 0, &count), what);
      std::vector<float> reference(count);
      check(c2g2_character_speaker_reference(job.character.get(), nullptr, model, 1, reference.data(),
                                             reference.size(), &count),
            what);
      check(c2g2_session_set_reference(session, reference.data(), reference.size()), what);
      return;
    }
    case SpeakerChoice::Kind::kMotionFrame: {
      const MotionHandle motion = read_motion(speaker.path);
      check(c2g2_session_set_reference_from_motion(session, motion.get(), speaker.frame),
            "using frame " + std::to_string(speaker.frame) + " of " + speaker.path + " as the speaker");
      return;
    }
    case SpeakerChoice::Kind::kProfile:
      check(c2g2_session_set_reference_file(session, speaker.path.c_str(), 0),
            "using speaker profile " + speaker.path);
      return;
  }
}

}  // namespace

c2g2_run_options run_options(const GenerationJob& job) {
  const SamplerSettings& settings = job.settings;
  c2g2_run_options options;
  c2g2_run_options_init(&options);
  options.sampler = settings.sampler == Sampler::kDdpm ? C2G2_SAMPLER_DDPM : C2G2_SAMPLER_DDIM;
  options.steps = settings.steps;
  options.ddim_eta = settings.ddim_eta;
  if (settings.guidance_scale) options.guidance_scale = *settings.guidance_scale;
  options.seed = settings.seed;
  options.precision = precision_option(settings.precision);
  options.threads = job.threads;
  options.pin_radius = job.pin_radius;
  return options;
}

void configure_session(c2g2_session* session, const c2g2_model* model, const GenerationJob& job) {
  check(c2g2_session_clear_pins(session), "clearing the keyframe pins");
  for (const auto& [frame, pose] : job.pins)
    check(c2g2_session_set_pin(session, frame, pose.data(), pose.size()),
          "pinning frame " + std::to_string(frame));
  set_speaker_reference(session, model, job);
}

}  // namespace c2g2::viewer
