// c2g2_motion_*: gesture clips made by the caller, read from and written to
// .json / .c2m, and their data copied out into caller buffers.
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "motion/motion_beats.h"
#include "motion/motion_io.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

DirRepresentation representation_from(int32_t value) {
  require_range(value, C2G2_REPRESENTATION_UNIT, C2G2_REPRESENTATION_REAL_LENGTH, "representation");
  return value == C2G2_REPRESENTATION_UNIT ? DirRepresentation::kUnit : DirRepresentation::kRealLength;
}

void require_format(int32_t format) { require_range(format, C2G2_MOTION_FORMAT_JSON, C2G2_MOTION_FORMAT_C2M, "format"); }

}  // namespace

namespace c2g2::capi {

c2g2_motion* new_motion_handle(Motion motion) {
  auto* handle = new c2g2_motion;
  handle->motion = std::move(motion);
  return handle;
}

}  // namespace c2g2::capi

extern "C" {

C2G2_API c2g2_status c2g2_motion_create(const char* skeleton, int32_t representation, double fps, int64_t frames,
                                        const float* dirs, size_t count, c2g2_motion** out_motion) {
  return guarded("c2g2_motion_create", [&] {
    require(skeleton, "skeleton");
    require(out_motion, "out_motion");
    Motion m;
    m.skeleton = skeleton_kind_from_name(skeleton);
    m.representation = representation_from(representation);
    m.fps = fps;
    if (frames < 0 || frames > Motion::kMaxFrames)
      fail(ErrorCode::kInvalidArgument, "frames must be in [0, " + std::to_string(Motion::kMaxFrames) + "], got " +
                                            std::to_string(frames));
    m.frames = frames;
    const size_t expected = static_cast<size_t>(frames) * static_cast<size_t>(m.spec().dir_vec_width());
    if (count != expected)
      fail(ErrorCode::kInvalidArgument, "count is " + std::to_string(count) + ", expected frames × " +
                                            std::to_string(m.spec().dir_vec_width()) + " = " + std::to_string(expected));
    if (count) m.dirs.assign(require(dirs, "dirs"), dirs + count);
    m.provenance = {{"generator", "c2g2_motion_create"}};
    m.validate("motion");
    *out_motion = new_motion_handle(std::move(m));
  });
}

C2G2_API c2g2_status c2g2_motion_read_file(const char* path, c2g2_motion** out_motion) {
  return guarded("c2g2_motion_read_file", [&] {
    require(path, "path");
    require(out_motion, "out_motion");
    *out_motion = new_motion_handle(read_motion(path));
  });
}

C2G2_API c2g2_status c2g2_motion_decode(const void* data, size_t size, int32_t format, c2g2_motion** out_motion) {
  return guarded("c2g2_motion_decode", [&] {
    require(data, "data");
    require(out_motion, "out_motion");
    require_format(format);
    const std::string bytes(static_cast<const char*>(data), size);
    *out_motion = new_motion_handle(format == C2G2_MOTION_FORMAT_JSON ? decode_motion_json(bytes, "motion buffer")
                                                                      : decode_motion_c2m(bytes, "motion buffer"));
  });
}

C2G2_API c2g2_status c2g2_motion_write_file(const c2g2_motion* motion, const char* path, int32_t include_joints) {
  return guarded("c2g2_motion_write_file", [&] {
    require_handle(motion, "motion");
    require(path, "path");
    MotionWriteOptions options;
    options.include_joints = include_joints != 0;
    write_motion(path, motion->motion, options);
  });
}

C2G2_API c2g2_status c2g2_motion_encode(const c2g2_motion* motion, int32_t format, void* dst, size_t capacity,
                                        size_t* written) {
  return guarded("c2g2_motion_encode", [&] {
    require_handle(motion, "motion");
    require_format(format);
    require(written, "written");
    const std::string bytes =
        format == C2G2_MOTION_FORMAT_JSON ? encode_motion_json(motion->motion) : encode_motion_c2m(motion->motion);
    copy_bytes_out(bytes, dst, capacity, written, "the encoded motion");
  });
}

C2G2_API void c2g2_motion_destroy(c2g2_motion* motion) { destroy_handle(motion); }

C2G2_API c2g2_status c2g2_motion_frame_count(const c2g2_motion* motion, int64_t* out_frames) {
  return get_property("c2g2_motion_frame_count", motion, "motion", out_frames,
                      [](const c2g2_motion& m) { return m.motion.frames; });
}

C2G2_API c2g2_status c2g2_motion_fps(const c2g2_motion* motion, double* out_fps) {
  return get_property("c2g2_motion_fps", motion, "motion", out_fps, [](const c2g2_motion& m) { return m.motion.fps; });
}

C2G2_API c2g2_status c2g2_motion_bone_count(const c2g2_motion* motion, int32_t* out_bones) {
  return get_property("c2g2_motion_bone_count", motion, "motion", out_bones,
                      [](const c2g2_motion& m) { return m.motion.spec().bone_count(); });
}

C2G2_API c2g2_status c2g2_motion_joint_count(const c2g2_motion* motion, int32_t* out_joints) {
  return get_property("c2g2_motion_joint_count", motion, "motion", out_joints,
                      [](const c2g2_motion& m) { return m.motion.spec().joint_count(); });
}

C2G2_API c2g2_status c2g2_motion_representation(const c2g2_motion* motion, int32_t* out_representation) {
  return get_property("c2g2_motion_representation", motion, "motion", out_representation, [](const c2g2_motion& m) {
    return m.motion.representation == DirRepresentation::kUnit ? C2G2_REPRESENTATION_UNIT
                                                               : C2G2_REPRESENTATION_REAL_LENGTH;
  });
}

C2G2_API c2g2_status c2g2_motion_skeleton(const c2g2_motion* motion, const char** out_skeleton) {
  return get_property("c2g2_motion_skeleton", motion, "motion", out_skeleton,
                      [](const c2g2_motion& m) { return m.motion.spec().name.c_str(); });
}

C2G2_API c2g2_status c2g2_motion_copy_dirs(const c2g2_motion* motion, float* dst, size_t capacity, size_t* written) {
  return guarded("c2g2_motion_copy_dirs", [&] {
    require_handle(motion, "motion");
    copy_out(motion->motion.dirs, dst, capacity, written, "the direction vectors");
  });
}

C2G2_API c2g2_status c2g2_motion_copy_joint_positions(const c2g2_motion* motion, float* dst, size_t capacity,
                                                      size_t* written) {
  return guarded("c2g2_motion_copy_joint_positions", [&] {
    require_handle(motion, "motion");
    copy_out(motion->motion.joint_positions(), dst, capacity, written, "the joint positions");
  });
}

C2G2_API c2g2_status c2g2_motion_joint_parents(const c2g2_motion* motion, int32_t* dst, size_t capacity,
                                               size_t* written) {
  return guarded("c2g2_motion_joint_parents", [&] {
    require_handle(motion, "motion");
    const SkeletonSpec& spec = motion->motion.spec();
    std::vector<int32_t> parents(static_cast<size_t>(spec.joint_count()), -1);
    for (const Bone& bone : spec.bones) parents[static_cast<size_t>(bone.child)] = bone.parent;
    copy_out(parents, dst, capacity, written, "the joint parents");
  });
}

C2G2_API c2g2_status c2g2_motion_provenance(const c2g2_motion* motion, const char* key, const char** out_value) {
  return guarded("c2g2_motion_provenance", [&] {
    require_handle(motion, "motion");
    require(key, "key");
    require(out_value, "out_value");
    const auto it = motion->motion.provenance.find(key);
    if (it == motion->motion.provenance.end())
      fail(ErrorCode::kInvalidArgument, std::string("the motion has no provenance entry '") + key + "'");
    *out_value = it->second.c_str();
  });
}

C2G2_API c2g2_status c2g2_motion_strokes(const c2g2_motion* motion, double* dst, size_t capacity, size_t* written) {
  return guarded("c2g2_motion_strokes", [&] {
    require_handle(motion, "motion");
    copy_out(stroke_times(motion->motion), dst, capacity, written, "the stroke times");
  });
}

}  // extern "C"
