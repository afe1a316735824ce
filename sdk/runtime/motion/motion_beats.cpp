#include "motion/motion_beats.h"

#include <algorithm>
#include <cmath>

#include "audio/audio_windows.h"
#include "core/error.h"
#include "motion/motion.h"

namespace c2g2 {
namespace {

constexpr double kNormEpsilon = 1e-12;  // F.normalize's floor on the norm

MotionBeatConstants make_expressive() {
  MotionBeatConstants c;
  c.pairs = {{0, 1},   {0, 2},   {1, 3},   {3, 4},   {5, 6},   {6, 7},   {8, 9},   {9, 10},  {11, 12},
             {12, 13}, {14, 15}, {15, 16}, {17, 18}, {18, 19}, {17, 5},  {5, 8},   {8, 14},  {14, 11},
             {2, 20},  {20, 21}, {22, 23}, {23, 24}, {25, 26}, {26, 27}, {28, 29}, {29, 30}, {31, 32},
             {32, 33}, {34, 35}, {35, 36}, {34, 22}, {22, 25}, {25, 31}, {31, 28}, {0, 37},  {37, 38},
             {37, 39}, {38, 40}, {39, 41}, {4, 42},  {21, 43}};
  c.change_angle = {
      0.0027804733254015446, 0.002761547453701496,  0.005953566171228886,  0.013764726929366589,
      0.022748252376914024,  0.039307352155447006,  0.03733552247285843,   0.03775784373283386,
      0.0485558956861496,    0.032914578914642334,  0.03800227493047714,   0.03757007420063019,
      0.027338404208421707,  0.01640886254608631,   0.003166505601257086,  0.0017252820543944836,
      0.0018696568440645933, 0.0016072227153927088, 0.005681346170604229,  0.013287615962326527,
      0.021516695618629456,  0.033936675637960434,  0.03094293735921383,   0.03378918394446373,
      0.044323261827230453,  0.034706637263298035,  0.03369896858930588,   0.03573163226246834,
      0.02628341130912304,   0.014071882702410221,  0.0029828345868736506, 0.0015706412959843874,
      0.0017107439925894141, 0.0014634154504165053, 0.004873405676335096,  0.002998138777911663,
      0.0030240598134696484, 0.0009890805231407285, 0.0012279648799449205, 0.047324635088443756,
      0.04472292214632034};
  c.threshold = 0.001;
  c.palm_normals = true;
  c.vector_count = skeleton_spec(SkeletonKind::kTedExpressive).bone_count() + 2;
  return c;
}

MotionBeatConstants make_ted_gesture() {
  MotionBeatConstants c;
  // Neck→shoulder vs upper arm, upper arm vs forearm, on both sides.
  c.pairs = {{3, 4}, {4, 5}, {6, 7}, {7, 8}};
  c.change_angle = {0.0034540758933871984, 0.007043459918349981, 0.003493624273687601, 0.007205077446997166};
  c.threshold = 0.03;
  c.palm_normals = false;
  c.vector_count = skeleton_spec(SkeletonKind::kTedGesture).bone_count();
  return c;
}

struct Vec3 {
  double x, y, z;
};

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// One frame's vectors (bones, then palm normals), normalised as asked.
std::vector<Vec3> frame_vectors(const MotionBeatConstants& constants, const float* bones, int bone_count,
                                BcNormalization normalization) {
  std::vector<Vec3> v(static_cast<size_t>(constants.vector_count));
  for (int b = 0; b < bone_count; ++b) v[static_cast<size_t>(b)] = {bones[3 * b], bones[3 * b + 1], bones[3 * b + 2]};
  // Palm normals come from the vectors before any normalisation.
  if (constants.palm_normals) {
    v[static_cast<size_t>(bone_count)] = cross(v[11], v[17]);
    v[static_cast<size_t>(bone_count) + 1] = cross(v[28], v[34]);
  }
  const auto scale = [](double squared_norm) { return 1.0 / std::max(std::sqrt(squared_norm), kNormEpsilon); };
  if (normalization == BcNormalization::kPerBone) {
    for (Vec3& u : v) {
      const double s = scale(u.x * u.x + u.y * u.y + u.z * u.z);
      u = {u.x * s, u.y * s, u.z * s};
    }
  } else {
    double squared_norm = 0.0;
    for (const Vec3& u : v) squared_norm += u.x * u.x + u.y * u.y + u.z * u.z;
    const double s = scale(squared_norm);
    for (Vec3& u : v) u = {u.x * s, u.y * s, u.z * s};
  }
  return v;
}

}  // namespace

BcNormalization official_bc_normalization(SkeletonKind kind) {
  return kind == SkeletonKind::kTedExpressive ? BcNormalization::kPerFrame : BcNormalization::kPerBone;
}

const MotionBeatConstants& motion_beat_constants(SkeletonKind kind) {
  static const MotionBeatConstants expressive = make_expressive();
  static const MotionBeatConstants ted_gesture = make_ted_gesture();
  return kind == SkeletonKind::kTedExpressive ? expressive : ted_gesture;
}

MotionBeats motion_beats(SkeletonKind kind, const float* unit_dir_vec, int64_t frames,
                         BcNormalization normalization) {
  if (frames < 1 || unit_dir_vec == nullptr)
    fail(ErrorCode::kInvalidArgument, "motion_beats: need at least one frame of direction vectors");
  const MotionBeatConstants& constants = motion_beat_constants(kind);
  const int bone_count = skeleton_spec(kind).bone_count();
  const size_t pair_count = constants.pairs.size();
  const double pi = std::acos(-1.0);

  MotionBeats result;
  result.angles.resize(static_cast<size_t>(frames) * pair_count);
  for (int64_t t = 0; t < frames; ++t) {
    const std::vector<Vec3> v = frame_vectors(constants, unit_dir_vec + t * 3 * bone_count, bone_count, normalization);
    for (size_t p = 0; p < pair_count; ++p) {
      const Vec3& a = v[static_cast<size_t>(constants.pairs[p].first)];
      const Vec3& b = v[static_cast<size_t>(constants.pairs[p].second)];
      const double inner = std::clamp(a.x * b.x + a.y * b.y + a.z * b.z, -1.0, 1.0);
      result.angles[static_cast<size_t>(t) * pair_count + p] = std::acos(inner) / pi;
    }
  }

  // c_t = Σ_p |a_t − a_{t−1}| / change_angle[p] / #pairs, in pair order.
  result.angle_change.assign(static_cast<size_t>(frames), 0.0);
  for (int64_t t = 1; t < frames; ++t) {
    double change = 0.0;
    for (size_t p = 0; p < pair_count; ++p) {
      const double step = std::abs(result.angles[static_cast<size_t>(t) * pair_count + p] -
                                   result.angles[static_cast<size_t>(t - 1) * pair_count + p]);
      change += step / constants.change_angle[p] / static_cast<double>(pair_count);
    }
    result.angle_change[static_cast<size_t>(t)] = change;
  }

  const std::vector<double>& c = result.angle_change;
  for (int64_t t = 2; t + 1 < frames; ++t) {
    const double prev = c[static_cast<size_t>(t - 1)], here = c[static_cast<size_t>(t)],
                 next = c[static_cast<size_t>(t + 1)];
    if (here < prev && here < next && (prev - here >= constants.threshold || next - here >= constants.threshold)) {
      result.frames.push_back(t);
      result.times.push_back(static_cast<double>(t) / kMotionFps);
    }
  }
  return result;
}

std::vector<double> stroke_times(const Motion& motion) {
  if (motion.representation != DirRepresentation::kUnit)
    fail(ErrorCode::kInvalidArgument, "strokes are found in unit-direction motions; this one has real-length bone vectors");
  std::vector<double> times;
  if (motion.frames == 0) return times;
  for (const int64_t frame :
       motion_beats(motion.skeleton, motion.dirs.data(), motion.frames, official_bc_normalization(motion.skeleton)).frames)
    times.push_back(static_cast<double>(frame) / motion.fps);
  return times;
}

}  // namespace c2g2
