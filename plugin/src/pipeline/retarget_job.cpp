#include "pipeline/retarget_job.h"

#include <algorithm>
#include <filesystem>

#include "bvh/bvh_export.h"
#include "core/error.h"
#include "gltf/gltf_character.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "mannequin/mannequin.h"
#include "preview/preview_render.h"
#include "retarget/pose_layering.h"
#include "retarget/retarget_presets.h"
#include "retarget/retargeter.h"

namespace c2g2 {
namespace {

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void check(const RetargetJob& job) {
  if (job.out.empty()) fail(ErrorCode::kInvalidArgument, "no output file given");
  if (!is_retarget_output(job.out))
    fail(ErrorCode::kInvalidArgument, job.out + ": the output must end in .glb, .gltf or .bvh");
  if (!job.map_file.empty() && !job.preset.empty()) fail(ErrorCode::kInvalidArgument, "give --map or --preset, not both");
  if (job.skeleton_only && !job.character.empty())
    fail(ErrorCode::kInvalidArgument, "--skeleton-only replaces the built-in mannequin; it cannot be used with --character");
  if (!job.ted_bvh.empty() && extension(job.ted_bvh) != ".bvh")
    fail(ErrorCode::kInvalidArgument, job.ted_bvh + ": the TED skeleton BVH must end in .bvh");
  if (!job.preview.empty() && extension(job.preview) != ".png")
    fail(ErrorCode::kInvalidArgument, job.preview + ": the preview must end in .png");
  if (!job.report.empty() && extension(job.report) != ".json")
    fail(ErrorCode::kInvalidArgument, job.report + ": the report must end in .json");
  for (const std::string* path : {&job.out, &job.ted_bvh, &job.preview, &job.report})
    if (!path->empty()) check_output_location(*path);
  check_distinct_outputs({job.out, job.ted_bvh, job.preview, job.report});
}

RetargetMap choose_map(const RetargetJob& job, const CharacterSkeleton& skeleton) {
  if (!job.map_file.empty()) return read_retarget_map(job.map_file);
  if (!job.preset.empty()) return retarget_preset(job.preset);
  return detect_retarget_map(skeleton);
}

// The character, its bound map and the base clip, all checked.
struct Prepared {
  GltfCharacter character;
  BoundRetargetMap map;
  const GltfClip* base_clip() const { return clip < 0 ? nullptr : &character.clips[size_t(clip)]; }
  int clip = -1;  // index into character.clips
};

Prepared prepare(const RetargetJob& job) {
  check(job);
  Prepared p;
  p.character = job.character.empty() ? default_character(!job.skeleton_only) : read_gltf_character(job.character, job.character_files);
  const std::string label = job.character.empty() ? "built-in mannequin" : job.character;
  p.map = bind_retarget_map(choose_map(job, p.character.skeleton), p.character.skeleton, &p.character.document.json, label);
  if (!p.character.skinned) p.map.report.notes.push_back("no skin: the node hierarchy is animated as the skeleton");
  if (!job.base_clip.empty()) p.clip = int(&find_clip(p.character.clips, job.base_clip, label) - p.character.clips.data());
  // The mask and weight are checked here too, before any motion is made.
  mask_weights(p.map, p.character.skeleton.joint_count(), job.mask, job.weight);
  return p;
}

}  // namespace

bool is_retarget_output(const std::string& path) {
  const std::string ext = extension(path);
  return ext == ".glb" || ext == ".gltf" || ext == ".bvh";
}

std::string RetargetJobReport::text() const {
  std::string out = map.text();
  if (proportions) out += proportions->text() + "\n";
  if (body) out += body->text() + "\n";
  for (const std::string& f : written) out += "wrote " + f + "\n";
  return out;
}

void check_retarget_job(const RetargetJob& job) { prepare(job); }

RetargetJobReport run_retarget_job(const RetargetJob& job, const Motion& motion, const std::string& motion_label) {
  const Prepared p = prepare(job);
  check_retargetable(motion, motion_label);
  const GltfCharacter& character = p.character;
  const BoundRetargetMap& map = p.map;
  RetargetOptions options;
  options.mask = job.mask;
  options.weight = job.weight;
  options.base_clip = p.base_clip();
  if (job.body_correction) options.body = fit_body_capsules(character, map);
  options.proportions = job.proportions;
  const RetargetResult result = retarget(source_drivers(motion), character.skeleton, map, options);

  // Every file is staged before the first one replaces its target.
  StagedFiles files;
  RetargetJobReport report;
  report.map = map.report;
  report.proportions = result.proportions;
  report.body = result.body_correction;
  auto stage = [&](const std::string& path, const std::string& bytes) {
    files.stage(path, bytes);
    report.written.push_back(path);
  };
  if (extension(job.out) == ".bvh") {
    stage(job.out, encode_character_bvh(character.skeleton, result, map.metres_per_unit));
  } else {
    GltfDocument doc = character.document;
    add_animation(doc, character.skeleton, result, job.animation);
    stage(job.out, encode_gltf_document(job.out, doc));
  }
  if (!job.ted_bvh.empty()) stage(job.ted_bvh, encode_ted_bvh(motion));
  if (!job.preview.empty()) {
    PreviewOptions preview;
    preview.frames = job.preview_frames;
    stage(job.preview, encode_png(render_preview(character.skeleton, map, result, preview)));
  }
  if (!job.report.empty()) {
    nlohmann::ordered_json json = retarget_report_json(map, job.character.empty() ? "built-in mannequin" : job.character);
    if (const auto& p = result.proportions)
      json["proportions"] = {{"mode", p->mode}, {"applied", p->applied}, {"source_arm_ratio", p->source_arm_ratio},
                             {"character_arm_ratio", p->character_arm_ratio}, {"frames", p->frames},
                             {"frames_moved", p->frames_moved}, {"mean_shift", p->mean_shift}, {"max_shift", p->max_shift}};
    if (const auto& b = result.body_correction)
      json["body_correction"] = {{"frames", b->frames},
                                 {"frames_corrected", b->frames_corrected},
                                 {"max_deg", b->max_deg},
                                 {"mean_deg", b->mean_deg},
                                 {"frames_overlapping_before", b->frames_overlapping_before},
                                 {"frames_overlapping_after", b->frames_overlapping_after},
                                 {"deepest_overlap_before", b->worst_depth_before},
                                 {"deepest_overlap_after", b->worst_depth_after}};
    stage(job.report, json.dump(2) + "\n");
  }
  files.commit();
  return report;
}

}  // namespace c2g2
