// c2g2 retarget: a generated motion file onto a character (the user's rigged
// glTF humanoid or the built-in mannequin) as .glb / .gltf / .bvh.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "core/error.h"
#include "motion/motion_io.h"
#include "pipeline/retarget_job.h"
#include "retarget/proportion_fit.h"
#include "retarget/retarget_presets.h"

namespace c2g2::cli {
namespace {

std::vector<int64_t> parse_frames(const std::string& text) {
  std::vector<int64_t> out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    try {
      size_t used = 0;
      out.push_back(std::stoll(text.substr(at, comma - at), &used));
      if (used != comma - at) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      fail(ErrorCode::kInvalidArgument, "--preview-frames expects frame numbers separated by commas, got '" + text + "'");
    }
    at = comma + 1;
  }
  return out;
}

}  // namespace

void add_retarget_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("retarget", "Put a generated motion on a character: animated glTF or BVH");
  auto job = std::make_shared<RetargetJob>();
  auto motion = std::make_shared<std::string>();
  auto frames = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  std::string presets;
  for (const std::string& p : retarget_preset_names()) presets += (presets.empty() ? "" : ", ") + p;
  cmd->add_option("--motion", *motion, "Motion file (.json / .c2m), TED Expressive or TED Gesture")->required();
  cmd->add_option("--character", job->character, "Rigged humanoid (.glb / .gltf); default: the built-in mannequin");
  cmd->add_flag("--allow-outside-uris", job->character_files.allow_outside_folder,
                "Let a .gltf character's buffer and image URIs name files outside its folder");
  cmd->add_option("--map", job->map_file, "Retarget map file (assets_schema/retarget_map.schema.json)");
  cmd->add_option("--preset", job->preset, "Retarget map preset: " + presets + " (default: detect from the skeleton and joint names)");
  cmd->add_option("--mask", job->mask, "Body parts to animate: full, upper, arms, hands, head")->capture_default_str();
  cmd->add_flag("--body-correction,!--no-body-correction", job->body_correction,
                "Keep the hands and forearms out of the body (default on)");
  cmd->add_option("--proportions", job->proportions,
                  "Place the hands by the gesture's positions relative to the shoulders: auto (where the arms are short "
                  "for the shoulders, the usual game character), on, off (bone directions only)")
      ->transform(CLI::CheckedTransformer(proportion_mode_names(), CLI::ignore_case))
      ->default_str("auto");
  cmd->add_option("--weight", job->weight, "How much of the gesture to blend in, 0..1")->capture_default_str();
  cmd->add_option("--base-clip", job->base_clip, "Layer over this animation of the character (idle, locomotion)");
  cmd->add_flag("--skeleton-only", job->skeleton_only, "Without --character: the mannequin's skeleton, no mesh");
  cmd->add_option("--out", job->out, "Output .glb, .gltf or .bvh")->required();
  cmd->add_option("--ted-bvh", job->ted_bvh, "Also write the TED skeleton itself as BVH");
  cmd->add_option("--preview", job->preview, "Also write a PNG preview of some frames");
  cmd->add_option("--preview-frames", *frames, "Frames for the preview, e.g. 0,30,60 (default: four spread over the take)");
  cmd->add_option("--report", job->report,
                  "Also write how the map was found and bound, as JSON: bones matched, and for a detected map each bone's "
                  "reason and the confidence (assets_schema/retarget_report.schema.json)");
  cmd->add_option("--animation-name", job->animation.name, "Name of the glTF animation")->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "Print nothing but errors");
  cmd->callback([job, motion, frames, quiet] {
    if (!frames->empty()) job->preview_frames = parse_frames(*frames);
    const RetargetJobReport report = run_retarget_job(*job, read_motion(*motion), *motion);
    if (!*quiet) std::fputs(report.text().c_str(), stderr);
  });
}

}  // namespace c2g2::cli
