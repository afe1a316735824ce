// Motion beats (reference spec §9.5): frames where the summed change of the
// angles between listed bone pairs dips to a local minimum, the end of a
// gesture's stroke. The Beat Consistency metric (sdk/offline/metrics) scores
// them against speech onsets; live streams report them as gesture events.
//
// Motion is computed in float64 from the float32 input; the official torch
// code runs in float32, which moves the angle change c_t by ≤ 5e-5 (per bone)
// or ≤ 2e-6 (per frame), below every decision margin of ../golden/bc.
#pragma once

#include <cstdint>
#include <vector>

#include "motion/skeleton.h"

namespace c2g2 {

// The reference code normalises the bone vectors in one of two ways.
enum class BcNormalization {
  // F.normalize over the whole frame vector (44 × 3 values for Expressive), so
  // the bones are not unit length and angle changes come out ~43× smaller:
  // what the official C2G2 (and DiffGesture) test_expressive.py runs, hence
  // the paper's TED Expressive BC numbers.
  kPerFrame,
  // Every bone vector to unit length: HA2G's evaluation, the script that
  // produced the change_angle constants, and both official test_ted.py.
  kPerBone,
};

// The variant the official test script of `kind` runs.
BcNormalization official_bc_normalization(SkeletonKind kind);

struct AnglePair {
  int first;   // bone vector index
  int second;
};

// Constants of the official evaluation for one skeleton.
struct MotionBeatConstants {
  // Expressive also indexes the two palm normals appended after its 42 bones:
  // 42 = cross(v11, v17) (left), 43 = cross(v28, v34) (right).
  std::vector<AnglePair> pairs;
  std::vector<double> change_angle;  // per pair, the dataset's mean angle change
  double threshold;                  // minimum depth of a beat's dip
  bool palm_normals;
  int vector_count;  // bones, plus the palm normals
};
const MotionBeatConstants& motion_beat_constants(SkeletonKind kind);

struct MotionBeats {
  std::vector<double> angles;        // frames × pairs: arccos(clamp(vᵢ·vₖ, −1, 1)) / π
  std::vector<double> angle_change;  // c_t per frame, c_0 = 0
  std::vector<int64_t> frames;       // beat frames t ∈ [2, frames − 2]
  std::vector<double> times;         // t / 15 s
};

// unit_dir_vec: frames × bones × 3, the model output plus mean_dir_vec (the
// vectors the official code feeds to BC, not re-normalised beforehand).
// Frame t is a beat when c_t is a strict local minimum whose dip on either
// side is at least the threshold.
MotionBeats motion_beats(SkeletonKind kind, const float* unit_dir_vec, int64_t frames,
                         BcNormalization normalization);

struct Motion;
// The strokes of a unit-direction motion, in seconds from its first frame:
// its beats under the official test script's normalisation, the markers an
// export carries. A real-length motion is refused.
std::vector<double> stroke_times(const Motion& motion);

}  // namespace c2g2
