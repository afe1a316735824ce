// Motion capture → a TED Expressive Motion, the SDK's training-data form.
// Pipeline: read the file (BVH or SMPL-X .npz, by extension), forward
// kinematics per source frame, the joint map → 43 TED joints in TED metres
// and axes, resampling of those positions to the target rate as the official
// preprocessing does (resample.h), then direction vectors child − parent.
// See docs/mocap_import.md.
#pragma once

#include <string>
#include <vector>

#include "mocap/joint_map.h"
#include "mocap/source_pose.h"
#include "motion/motion.h"

namespace c2g2 {

enum class MocapFormat { kBvh, kSmplxNpz };
// By extension (.bvh, .npz), case-insensitive; throws kInvalidArgument.
MocapFormat mocap_format_for_path(const std::string& path);

struct MocapImportOptions {
  DirRepresentation representation = DirRepresentation::kUnit;
  double target_fps = 15.0;  // the official motion_resampling_framerate
  // Overrides the source's frame rate (needed for an .npz without one);
  // 0: the file's.
  double source_fps = 0.0;
  // Real length only: 42 bone lengths in metres, TED table order, applied to
  // the unit directions. Empty: the source's own lengths for BVH, the TED
  // table for SMPL-X (whose rest skeleton is not the actor's).
  std::vector<double> bone_lengths;
};

// Provenance records the source file and format, its frame count and rate,
// the map, and under "approximated_joints" the TED joints the map had to
// invent (mean_hand), comma-separated.
Motion import_mocap(const std::string& path, const JointMap& map, const MocapImportOptions& options = {});

// The source skeleton's joints, for writing a joint map: BVH joints in file
// order (End Sites as "<parent>_EndSite"), or the 55 SMPL-X joints.
SourceSkeleton list_mocap_joints(const std::string& path);

}  // namespace c2g2
