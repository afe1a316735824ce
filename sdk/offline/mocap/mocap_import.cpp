#include "mocap/mocap_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <memory>

#include "core/error.h"
#include "core/limits.h"
#include "mocap/bvh_reader.h"
#include "mocap/resample.h"
#include "mocap/smplx_npz.h"

namespace c2g2 {
namespace {

// A loaded source: its skeleton and a way to pose any frame.
struct Source {
  const char* format;
  SourceSkeleton skeleton;
  int64_t frames;
  double fps;             // 0: unknown
  bool measured_lengths;  // bone lengths are the actor's (BVH), not invented
  std::function<void(int64_t, SourcePose&)> pose;
};

void check_options(const MocapImportOptions& o) {
  if (!(o.target_fps >= kMinMotionFps && o.target_fps <= kMaxMotionFps))
    fail(ErrorCode::kInvalidArgument, "mocap import: target_fps " + std::to_string(o.target_fps) + " is outside [" +
                                          std::to_string(kMinMotionFps) + ", " + std::to_string(kMaxMotionFps) + "]");
  if (!(o.source_fps >= 0 && std::isfinite(o.source_fps)))
    fail(ErrorCode::kInvalidArgument, "mocap import: source_fps must be 0 (the file's) or positive");
  const size_t bones = static_cast<size_t>(skeleton_spec(SkeletonKind::kTedExpressive).bone_count());
  if (!o.bone_lengths.empty() && o.bone_lengths.size() != bones)
    fail(ErrorCode::kInvalidArgument, "mocap import: bone_lengths holds " + std::to_string(o.bone_lengths.size()) +
                                          " values, expected " + std::to_string(bones));
  for (double l : o.bone_lengths)
    if (!(l > 0 && std::isfinite(l)))
      fail(ErrorCode::kInvalidArgument, "mocap import: every bone length must be positive and finite");
}

}  // namespace

MocapFormat mocap_format_for_path(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".bvh") return MocapFormat::kBvh;
  if (ext == ".npz") return MocapFormat::kSmplxNpz;
  fail(ErrorCode::kInvalidArgument, path + ": unknown motion-capture format (expected .bvh or SMPL-X .npz)");
}

SourceSkeleton list_mocap_joints(const std::string& path) {
  if (mocap_format_for_path(path) == MocapFormat::kBvh) return read_bvh(path).skeleton();
  read_smplx_npz(path);  // proves the file is an SMPL-X motion
  return smplx_skeleton();
}

Motion import_mocap(const std::string& path, const JointMap& map, const MocapImportOptions& options) {
  check_options(options);
  Source source;
  if (mocap_format_for_path(path) == MocapFormat::kBvh) {
    auto bvh = std::make_shared<Bvh>(read_bvh(path));
    source = {"bvh", bvh->skeleton(), bvh->frames, bvh->fps(), true,
              [bvh](int64_t f, SourcePose& p) { bvh_pose(*bvh, f, p); }};
  } else {
    auto smplx = std::make_shared<SmplxMotion>(read_smplx_npz(path));
    source = {"smplx_npz", smplx_skeleton(), smplx->frames, smplx->fps, false,
              [smplx](int64_t f, SourcePose& p) { smplx_pose(*smplx, f, p); }};
  }
  if (options.source_fps > 0) source.fps = options.source_fps;
  if (source.fps <= 0) fail(ErrorCode::kParse, path + ": the file states no frame rate; set source_fps");

  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedExpressive);
  const size_t width = static_cast<size_t>(spec.joint_count()) * 3;
  const BoundJointMap bound(map, source.skeleton);
  std::vector<float> joints(static_cast<size_t>(source.frames) * width);
  SourcePose pose;
  for (int64_t f = 0; f < source.frames; ++f) {
    source.pose(f, pose);
    bound.apply(pose, joints.data() + static_cast<size_t>(f) * width);
  }
  const double duration = static_cast<double>(source.frames) / source.fps;
  const Resampled resampled = resample_linear(joints.data(), source.frames, width, duration, options.target_fps);
  if (resampled.frames > Motion::kMaxFrames)
    fail(ErrorCode::kInvalidArgument, path + ": " + std::to_string(resampled.frames) +
                                          " frames after resampling is more than a motion may hold");

  Motion m;
  m.skeleton = SkeletonKind::kTedExpressive;
  m.representation = options.representation;
  m.fps = options.target_fps;
  m.frames = resampled.frames;
  m.dirs = joints_to_dir_vec(spec, resampled.values.data(), resampled.frames);
  const bool rescale = options.representation == DirRepresentation::kRealLength &&
                       (!options.bone_lengths.empty() || !source.measured_lengths);
  if (options.representation == DirRepresentation::kUnit || rescale) normalise_bones(spec, m.dirs.data(), m.frames);
  if (rescale) {
    const size_t nb = static_cast<size_t>(spec.bone_count());
    for (size_t i = 0; i < m.dirs.size(); ++i) {
      const size_t b = i / 3 % nb;
      const double length = options.bone_lengths.empty() ? spec.bones[b].length : options.bone_lengths[b];
      m.dirs[i] = static_cast<float>(m.dirs[i] * length);
    }
  }

  m.provenance = {{"generator", "c2g2 mocap import"},
                  {"source", path},
                  {"source_format", source.format},
                  {"source_frames", std::to_string(source.frames)},
                  {"source_fps", std::to_string(source.fps)},
                  {"joint_map", map.name}};
  if (rescale)
    m.provenance["bone_lengths"] = options.bone_lengths.empty() ? "ted_expressive table" : "user supplied";
  std::string approximated;
  for (const std::string& name : map.approximated_joints()) approximated += (approximated.empty() ? "" : ",") + name;
  if (!approximated.empty()) m.provenance["approximated_joints"] = approximated;
  m.validate(path);
  return m;
}

}  // namespace c2g2
