#include "motion/dir_vec.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace c2g2 {
namespace {

void check_args(const SkeletonSpec& spec, const void* data, int64_t frames, const char* what) {
  if (frames < 0)
    fail(ErrorCode::kInvalidArgument, std::string(what) + ": negative frame count " + std::to_string(frames));
  if (frames > 0 && !data) fail(ErrorCode::kInvalidArgument, std::string(what) + ": null data for " + spec.name);
}

// In float64 throughout, then rounded: this reproduces the official
// convert_dir_vec_to_pose bit for bit (checked by the golden test).
std::vector<float> accumulate_joints(const SkeletonSpec& spec, const float* dirs, int64_t frames,
                                     const std::vector<double>& scale) {
  const size_t nb = spec.bones.size();
  const size_t nj = spec.joint_names.size();
  std::vector<float> joints(static_cast<size_t>(frames) * nj * 3);
  std::vector<double> pos(nj * 3);
  for (int64_t f = 0; f < frames; ++f) {
    const float* v = dirs + static_cast<size_t>(f) * nb * 3;
    std::fill(pos.begin(), pos.end(), 0.0);
    for (size_t b = 0; b < nb; ++b) {
      const Bone& bone = spec.bones[b];
      for (int k = 0; k < 3; ++k) {
        pos[bone.child * 3 + k] = pos[bone.parent * 3 + k] + scale[b] * static_cast<double>(v[b * 3 + k]);
      }
    }
    float* out = joints.data() + static_cast<size_t>(f) * nj * 3;
    for (size_t i = 0; i < nj * 3; ++i) out[i] = static_cast<float>(pos[i]);
  }
  return joints;
}

double norm3(const float* v) {
  const double x = v[0], y = v[1], z = v[2];
  return std::sqrt(x * x + y * y + z * z);
}

}  // namespace

std::vector<float> dir_vec_to_joints(const SkeletonSpec& spec, const float* dirs, int64_t frames) {
  check_args(spec, dirs, frames, "dir_vec_to_joints");
  std::vector<double> lengths;
  for (const Bone& bone : spec.bones) lengths.push_back(bone.length);
  return accumulate_joints(spec, dirs, frames, lengths);
}

std::vector<float> real_length_to_joints(const SkeletonSpec& spec, const float* dirs, int64_t frames,
                                         double multiplier) {
  check_args(spec, dirs, frames, "real_length_to_joints");
  if (!std::isfinite(multiplier)) fail(ErrorCode::kInvalidArgument, "real_length_to_joints: multiplier is not finite");
  return accumulate_joints(spec, dirs, frames, std::vector<double>(spec.bones.size(), multiplier));
}

std::vector<float> joints_to_dir_vec(const SkeletonSpec& spec, const float* joints, int64_t frames) {
  check_args(spec, joints, frames, "joints_to_dir_vec");
  const size_t nb = spec.bones.size();
  const size_t nj = spec.joint_names.size();
  std::vector<float> dirs(static_cast<size_t>(frames) * nb * 3);
  for (int64_t f = 0; f < frames; ++f) {
    const float* p = joints + static_cast<size_t>(f) * nj * 3;
    float* d = dirs.data() + static_cast<size_t>(f) * nb * 3;
    for (size_t b = 0; b < nb; ++b)
      for (int k = 0; k < 3; ++k) d[b * 3 + k] = p[spec.bones[b].child * 3 + k] - p[spec.bones[b].parent * 3 + k];
  }
  return dirs;
}

void add_mean_dir_vec(const SkeletonSpec& spec, float* dirs, int64_t frames) {
  check_args(spec, dirs, frames, "add_mean_dir_vec");
  const size_t width = spec.mean_dir_vec.size();
  for (size_t i = 0; i < static_cast<size_t>(frames) * width; ++i) dirs[i] += spec.mean_dir_vec[i % width];
}

void subtract_mean_dir_vec(const SkeletonSpec& spec, float* dirs, int64_t frames) {
  check_args(spec, dirs, frames, "subtract_mean_dir_vec");
  const size_t width = spec.mean_dir_vec.size();
  for (size_t i = 0; i < static_cast<size_t>(frames) * width; ++i) dirs[i] -= spec.mean_dir_vec[i % width];
}

void normalise_bones(const SkeletonSpec& spec, float* dirs, int64_t frames) {
  check_args(spec, dirs, frames, "normalise_bones");
  // Below this a direction is mostly rounding noise.
  constexpr double kMinLength = 1e-12;
  const size_t nb = spec.bones.size();
  for (size_t i = 0; i < static_cast<size_t>(frames) * nb; ++i) {
    float* v = dirs + i * 3;
    double n = norm3(v);
    if (!(n > kMinLength && std::isfinite(n))) {
      const float* mean = spec.mean_dir_vec.data() + (i % nb) * 3;
      for (int k = 0; k < 3; ++k) v[k] = mean[k];
      n = norm3(v);
    }
    for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(v[k] / n);
  }
}

std::vector<float> bone_lengths_of(const SkeletonSpec& spec, const float* dirs, int64_t frames) {
  check_args(spec, dirs, frames, "bone_lengths_of");
  std::vector<float> lengths(static_cast<size_t>(frames) * spec.bones.size());
  for (size_t i = 0; i < lengths.size(); ++i) lengths[i] = static_cast<float>(norm3(dirs + i * 3));
  return lengths;
}

}  // namespace c2g2
