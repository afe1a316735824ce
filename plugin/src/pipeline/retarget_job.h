// One retargeting run as the command line describes it: a generated motion
// onto a character (the user's glTF, or the built-in mannequin), written as
// .glb / .gltf / .bvh, with optional TED-skeleton BVH and PNG preview. Used
// by `c2g2 retarget` and by `c2g2 generate --character`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gltf/gltf_animation_export.h"
#include "gltf/gltf_document.h"
#include "motion/motion.h"
#include "retarget/map_detection.h"
#include "retarget/proportion_fit.h"
#include "retarget/retarget_result.h"

namespace c2g2 {

struct RetargetJob {
  std::string character;    // .glb / .gltf; empty: the built-in mannequin
  GltfReadOptions character_files;  // which files a .gltf character's URIs may name
  bool skeleton_only = false;  // without a character: the mannequin's skeleton, no mesh
  std::string map_file;     // at most one of map_file and preset; neither: auto-detect
  std::string preset;
  std::string mask = "full";
  double weight = 1.0;
  std::string base_clip;    // an animation of the character to layer over
  bool body_correction = true;  // keep the hands out of the body (body_correction.h)
  ProportionMode proportions = ProportionMode::kAuto;  // proportion_fit.h
  std::string out;          // .glb, .gltf or .bvh
  std::string ted_bvh;      // optional: the TED skeleton itself as BVH
  std::string preview;      // optional: PNG of preview_frames
  std::string report;       // optional: how the map was bound, as JSON (assets_schema/retarget_report.schema.json)
  std::vector<int64_t> preview_frames;
  AnimationExportOptions animation;
};

struct RetargetJobReport {
  RetargetReport map;
  std::optional<ProportionReport> proportions;
  std::optional<BodyCorrectionReport> body;
  std::vector<std::string> written;  // files, in the order written
  std::string text() const;
};

// Whether `path` names an output a retarget job writes (.glb, .gltf, .bvh).
bool is_retarget_output(const std::string& path);

// Everything run_retarget_job checks before it needs the motion: options,
// extensions, output locations (each folder writable, no two outputs the same
// file), the character and its map. For callers that make the motion
// at some cost and want to fail first.
void check_retarget_job(const RetargetJob& job);

// Checks the job before any work (as above), then writes its outputs all or
// none: each is staged beside its target and all are moved into place only
// when every one was written. Throws kInvalidArgument / kParse / kIo naming
// the file at fault; on an error every existing file is left as it was and no
// temporary remains.
// `motion_label` names the motion in messages.
RetargetJobReport run_retarget_job(const RetargetJob& job, const Motion& motion,
                                   const std::string& motion_label = "motion");

}  // namespace c2g2
