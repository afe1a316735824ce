// c2g2 generate: speech file → motion file, optionally real-length (SRD) and
// optionally regenerating one interval of an existing take (in-betweening);
// or, with a .glb / .gltf / .bvh output, straight onto a character.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "audio/speech_audio.h"
#include "commands.h"
#include "core/error.h"
#include "engine/gesture_session.h"
#include "motion/motion_io.h"
#include "progress_bar.h"
#include "shared_options.h"
#include "take_output.h"

namespace c2g2::cli {
namespace {

// Unset options take the model pack's sampler_defaults.
struct GenerateArgs {
  std::string model, audio, text, out, reference, seed_poses, inbetween, keep, character, preview, report;
  std::optional<std::string> sampler;
  std::vector<std::string> pins;
  int64_t pin_radius = kDefaultPinRadius;
  std::optional<uint64_t> seed;
  int64_t steps = 0;
  std::optional<double> eta;
  std::optional<double> guidance;
  int64_t reference_frame = 0;
  int threads = 0;
  std::string isa;
  std::string precision;
  std::string device;
  bool real_length = false, as_run = false, quiet = false, joints = false, allow_outside_uris = false;
};

std::pair<int64_t, int64_t> parse_interval(const std::string& text) {
  const size_t colon = text.find(':');
  try {
    if (colon != std::string::npos) {
      size_t used_a = 0, used_b = 0;
      const int64_t a = std::stoll(text.substr(0, colon), &used_a);
      const int64_t b = std::stoll(text.substr(colon + 1), &used_b);
      if (used_a == colon && used_b == text.size() - colon - 1) return {a, b};
    }
  } catch (const std::exception&) {
  }
  fail(ErrorCode::kInvalidArgument, "--inbetween expects FIRST:END frame numbers (END exclusive), got '" + text + "'");
}

struct PinArgument {
  int64_t frame = 0;
  std::string path;
  int64_t source_frame = 0;
};

// --pin FRAME:FILE[:SOURCE_FRAME]: the take's frame FRAME pinned to frame
// SOURCE_FRAME (default 0) of a unit motion file.
PinArgument parse_pin(const std::string& text) {
  const size_t first = text.find(':');
  const size_t last = text.rfind(':');
  auto number = [&](const std::string& digits) -> std::optional<int64_t> {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 12) return std::nullopt;
    return std::stoll(digits);
  };
  std::optional<int64_t> frame = first == std::string::npos ? std::nullopt : number(text.substr(0, first));
  PinArgument pin;
  pin.path = first == std::string::npos ? "" : text.substr(first + 1);
  if (last != first) {
    if (const auto n = number(text.substr(last + 1))) {
      pin.source_frame = *n;
      pin.path = text.substr(first + 1, last - first - 1);
    }
  }
  if (!frame || pin.path.empty())
    fail(ErrorCode::kInvalidArgument, "--pin expects FRAME:FILE[:SOURCE_FRAME], got '" + text + "'");
  pin.frame = *frame;
  return pin;
}

// Runs `set` and puts `path` in front of what it refuses.
template <class Set>
void from_file(const std::string& path, Set&& set) {
  try {
    set();
  } catch (const Error& e) {
    fail(e.code(), path + ": " + e.what());
  }
}

void run_generate(const GenerateArgs& a) {
  const TakeOutput output{a.out, a.character, "", a.preview, a.allow_outside_uris, a.joints, a.report};
  const bool animate = output.animates();
  if (!animate && (!a.character.empty() || !a.preview.empty() || !a.report.empty()))
    fail(ErrorCode::kInvalidArgument, "--character, --preview and --report need a .glb, .gltf or .bvh --out");
  // A bad character or output location fails before the sampling.
  check_take_output(output);
  if (a.audio.empty() == a.text.empty()) fail(ErrorCode::kInvalidArgument, "give exactly one of --audio FILE and --text TEXT");
  auto model = GestureModel::load(a.model.empty() ? default_model_dir() : a.model);
  SpeechAudio speech = input_speech(a.audio, a.text, a.quiet);

  GestureSession session(std::move(model));
  // The speech's onsets go into an exported animation's markers.
  const Waveform heard = animate ? speech.waveform : Waveform{};
  session.set_speech(std::move(speech.waveform));
  apply_sampler_settings(session,
                         SamplerSettings{a.sampler, a.steps, a.eta, a.guidance, a.seed, a.threads, a.isa, a.precision, a.device});
  session.set_as_run(a.as_run);
  session.set_pin_radius(a.pin_radius);
  if (const auto speaker = real_length_speaker(a.real_length, a.reference, a.reference_frame))
    session.set_reference(*speaker);
  if (!a.seed_poses.empty()) {
    const Motion seeds = read_motion(a.seed_poses);
    from_file(a.seed_poses, [&] { session.set_seed_poses_from_motion(seeds); });
  }
  for (const std::string& text : a.pins) {
    const PinArgument pin = parse_pin(text);
    const Motion source = read_motion(pin.path);
    from_file(pin.path, [&] { session.set_pin_from_motion(pin.frame, source, pin.source_frame); });
  }
  ProgressBar bar(a.inbetween.empty() ? "generating" : "in-betweening", !a.quiet);
  const RunProgress progress = [&bar](int64_t done, int64_t total) { return bar.update(done, total); };

  GenerationResult result;
  if (!a.inbetween.empty()) {
    if (a.keep.empty()) fail(ErrorCode::kInvalidArgument, "--inbetween needs --keep FILE (the take to keep)");
    const auto [begin, end] = parse_interval(a.inbetween);
    result = session.inbetween(read_motion(a.keep), begin, end, nullptr, progress);
  } else {
    if (!a.keep.empty()) fail(ErrorCode::kInvalidArgument, "--keep is only used with --inbetween");
    result = session.generate(nullptr, progress);
  }
  bar.finish();
  Motion& motion = a.real_length ? *result.real : result.unit;
  motion.provenance[a.text.empty() ? "audio" : "text"] = a.text.empty() ? a.audio : a.text;
  const WrittenTake written = write_take(output, motion, result.unit, heard);
  if (a.quiet) return;
  if (animate) {
    std::fputs(written.report.c_str(), stderr);
    return;
  }
  std::fprintf(stderr, "c2g2: wrote %s: %lld frames (%.2f s at %g fps), %s, %zu window(s) sampled, %d thread(s)\n",
               a.out.c_str(), static_cast<long long>(motion.frames), motion.frames / motion.fps, motion.fps,
               representation_name(motion.representation), result.sampled_windows.size(), result.threads);
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate co-speech gestures for a speech recording");
  auto a = std::make_shared<GenerateArgs>();
  add_speech_options(*cmd, a->model, a->audio, a->text);
  add_output_options(*cmd, a->out, a->character, a->allow_outside_uris);
  cmd->add_option("--preview", a->preview, "With a character output: also a PNG preview of four frames");
  cmd->add_option("--report", a->report,
                  "With a character output: also how the map was found and bound, as JSON "
                  "(assets_schema/retarget_report.schema.json)");
  cmd->add_option("--seed", a->seed, "Random seed: same seed, same motion (default: the model's)");
  cmd->add_option("--sampler", a->sampler, "ddpm (official) or ddim (fast) (default: the model's)")
      ->check(CLI::IsMember({"ddpm", "ddim"}));
  cmd->add_option("--steps", a->steps, "Reverse steps (default: DDPM the pack's schedule, DDIM 50)");
  cmd->add_option("--eta", a->eta, "DDIM eta: 0 deterministic .. 1 DDPM-like (default: the model's)");
  cmd->add_option("--guidance", a->guidance,
                  "Classifier-free guidance scale: how strongly the speech steers the motion (default: the model's)");
  add_real_length_options(*cmd, a->real_length, a->reference, a->reference_frame);
  cmd->add_option("--seed-poses", a->seed_poses, "Unit motion file whose first 4 frames seed the take");
  cmd->add_option("--inbetween", a->inbetween, "Regenerate frames FIRST:END of --keep, keep the rest");
  cmd->add_option("--keep", a->keep, "The take to in-between (a unit motion written by c2g2 generate)");
  cmd->add_option("--pin", a->pins,
                  "FRAME:FILE[:SOURCE_FRAME]: the take passes exactly through frame SOURCE_FRAME (default 0) of a "
                  "unit motion file at FRAME; repeatable");
  cmd->add_option("--pin-radius", a->pin_radius, "Frames on each side of a pin regenerated to lead into it (default 8)");
  cmd->add_option("--threads", a->threads, "Compute threads (default: all cores)");
  add_isa_option(*cmd, a->isa);
  add_precision_option(*cmd, a->precision);
  add_device_option(*cmd, a->device);
  cmd->add_flag("--as-run", a->as_run,
                "Reproduce the official scripts' train-mode quirks (batch-statistics BatchNorm, SRD codebook refit)");
  cmd->add_flag("--joints", a->joints, "Also store joint positions in the output");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar or warnings");
  cmd->callback([a] { run_generate(*a); });
}

}  // namespace c2g2::cli
