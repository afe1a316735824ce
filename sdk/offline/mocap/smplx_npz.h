// SMPL-X motion in the BEAT2 / EMAGE / AMASS .npz layout: per-frame
// axis-angle rotations of the 55 SMPL-X joints, local to the parent and
// relative to the body model's rest pose.
//
// The file holds no bone offsets and the SMPL-X body model (licensed, not
// shipped) is what would supply them. Forward kinematics here runs on a
// canonical rest skeleton instead (smplx_rest_positions): a T-pose, Y up,
// facing +Z, character's left at +X, metres, spine vertical, arms along ±x,
// palms down, straight fingers fanned along the arm, thumbs forward and out,
// upper-body lengths from the TED Expressive table (reference spec §2.1).
// Directions of the bones are therefore those of the true model up to its
// small rest-pose deviations; lengths are not the actor's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mocap/npz_archive.h"
#include "mocap/source_pose.h"

namespace c2g2 {

constexpr int kSmplxJoints = 55;

struct SmplxMotion {
  int64_t frames = 0;
  double fps = 0;              // mocap_frame_rate; 0 when the file has none
  std::vector<double> poses;   // frames × 55 × 3 axis-angle, radians
  std::vector<double> trans;   // frames × 3 pelvis translation, metres (zeros when absent)
  std::vector<std::string> keys;  // every key of the archive, for reports
};

// Keys: poses (frames × 165 or frames × 55 × 3, required), trans
// (frames × 3, optional), mocap_frame_rate or mocap_framerate (scalar,
// optional). Throws kParse naming the file and the key.
SmplxMotion read_smplx_npz(const std::string& path);
SmplxMotion smplx_motion_from_npz(const NpzFile& npz, const std::string& label);

// The standard SMPL-X joint names ("pelvis" … "right_thumb3") and parents.
const SourceSkeleton& smplx_skeleton();
// The canonical rest skeleton described above: 55 world positions.
const std::vector<glm::dvec3>& smplx_rest_positions();

// Forward kinematics of one frame on the canonical rest skeleton, pelvis at
// trans.
void smplx_pose(const SmplxMotion& motion, int64_t frame, SourcePose& pose);

}  // namespace c2g2
