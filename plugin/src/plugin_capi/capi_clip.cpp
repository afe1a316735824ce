// c2g2_retarget and c2g2_clip_*: a motion on a character, its pose at any
// time, and its export as glTF or BVH.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "bvh/bvh_export.h"
#include "c2g2/c2g2_plugin.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_structs.h"
#include "core/limits.h"
#include "plugin_capi/capi_retarget_common.h"
#include "plugin_capi/plugin_handles.h"
#include "gltf/gltf_animation_export.h"
#include "io/atomic_file.h"
#include "pipeline/retarget_job.h"
#include "preview/preview_render.h"
#include "retarget/retargeter.h"
#include "retarget/source_drivers.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

// A marker's kind or label, bounded before it is read further.
std::string marker_text(const char* text, const std::string& what) {
  const size_t length = strnlen(text, kMaxMarkerTextBytes + 1);
  if (length > kMaxMarkerTextBytes)
    fail(ErrorCode::kInvalidArgument, what + " is longer than " + std::to_string(kMaxMarkerTextBytes) + " bytes");
  return std::string(text, length);
}

std::vector<TimelineMarker> markers_from(const c2g2_marker* markers, size_t count) {
  if (count > kMaxExportMarkers)
    fail(ErrorCode::kInvalidArgument, "options->marker_count " + std::to_string(count) + " is more than " +
                                          std::to_string(kMaxExportMarkers));
  if (count > 0 && !markers) fail(ErrorCode::kInvalidArgument, "options->markers is NULL with a marker_count");
  std::vector<TimelineMarker> out;
  for (size_t i = 0; i < count; ++i) {
    const c2g2_marker& m = markers[i];
    const std::string what = "options->markers[" + std::to_string(i) + "]";
    if (!(m.seconds >= 0.0 && m.seconds <= kMaxMarkerSeconds))
      fail(ErrorCode::kInvalidArgument, what + ".seconds is not a time in 0 .. 24 h");
    if (!m.kind || !*m.kind) fail(ErrorCode::kInvalidArgument, what + ".kind is empty");
    out.push_back({m.seconds, marker_text(m.kind, what + ".kind"), m.label ? marker_text(m.label, what + ".label") : ""});
  }
  sort_markers_by_time(out);
  return out;
}

AnimationExportOptions export_options_from(const c2g2_export_options* given) {
  AnimationExportOptions o;
  if (!given) return o;
  c2g2_export_options defaults;
  c2g2_export_options_init(&defaults);
  const c2g2_export_options e = read_struct(*given, defaults, C2G2_STRUCT_EXPORT_OPTIONS, "options");
  if (e.animation_name) o.name = e.animation_name;
  if (o.name.empty()) fail(ErrorCode::kInvalidArgument, "options->animation_name is empty");
  o.markers = markers_from(e.markers, e.marker_count);
  return o;
}

GltfDocument animated_document(const c2g2_clip& clip, const AnimationExportOptions& options) {
  GltfDocument doc = clip.character->document;
  add_animation(doc, clip.character->skeleton, clip.result, options);
  return doc;
}

// The two frames around `time_s` and the blend between them.
struct FramePair {
  int64_t a = 0, b = 0;
  double t = 0.0;
};

FramePair frames_at(const RetargetResult& r, double time_s, int32_t playback) {
  FramePair p;
  if (r.frames <= 1) return p;
  const double duration = double(r.frames - 1) / r.fps;
  double t = time_s;
  if (playback == C2G2_PLAYBACK_LOOP) {
    t = std::fmod(t, duration);
    if (t < 0) t += duration;
  } else {
    t = std::clamp(t, 0.0, duration);
  }
  const double frame = t * r.fps;
  p.a = std::min<int64_t>(static_cast<int64_t>(std::floor(frame)), r.frames - 1);
  p.b = std::min<int64_t>(p.a + 1, r.frames - 1);
  p.t = std::clamp(frame - double(p.a), 0.0, 1.0);
  return p;
}

}  // namespace

extern "C" {

C2G2_API void c2g2_retarget_options_init(c2g2_retarget_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
  options->weight = 1.0;
  options->body_correction = 1;
}

C2G2_API void c2g2_export_options_init(c2g2_export_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
}

C2G2_API c2g2_status c2g2_retarget(const c2g2_character* character, const c2g2_retarget_map* map,
                                   const c2g2_motion* motion, const c2g2_retarget_options* options,
                                   c2g2_clip** out_clip) {
  return guarded("c2g2_retarget", [&] {
    require_handle(character, "character");
    if (map) require_handle(map, "map");
    require_handle(motion, "motion");
    require(out_clip, "out_clip");
    const c2g2_retarget_options o = retarget_options_from(options);
    const GltfCharacter& ch = *character->character;
    check_retargetable(motion->motion, "motion");
    auto clip = std::make_unique<c2g2_clip>();
    clip->character = character->character;
    clip->map = bind_retarget_map(map ? map->map : detect_retarget_map(ch.skeleton), ch.skeleton, &ch.document.json,
                                  ch.label);
    clip->result = retarget(source_drivers(motion->motion), ch.skeleton, clip->map, retarget_options_for(ch, clip->map, o));
    clip->report = clip->map.report.text();
    if (clip->result.proportions) clip->report += "\n" + clip->result.proportions->text();
    if (clip->result.body_correction) clip->report += "\n" + clip->result.body_correction->text();
    *out_clip = clip.release();
  });
}

C2G2_API void c2g2_clip_destroy(c2g2_clip* clip) { destroy_handle(clip); }

C2G2_API c2g2_status c2g2_clip_frame_count(const c2g2_clip* clip, int64_t* out_frames) {
  return get_property("c2g2_clip_frame_count", clip, "clip", out_frames, [](const c2g2_clip& c) { return c.result.frames; });
}

C2G2_API c2g2_status c2g2_clip_fps(const c2g2_clip* clip, double* out_fps) {
  return get_property("c2g2_clip_fps", clip, "clip", out_fps, [](const c2g2_clip& c) { return c.result.fps; });
}

C2G2_API c2g2_status c2g2_clip_duration(const c2g2_clip* clip, double* out_seconds) {
  return get_property("c2g2_clip_duration", clip, "clip", out_seconds, [](const c2g2_clip& c) {
    return c.result.frames > 1 ? double(c.result.frames - 1) / c.result.fps : 0.0;
  });
}

C2G2_API c2g2_status c2g2_clip_joint_count(const c2g2_clip* clip, int32_t* out_joints) {
  return get_property("c2g2_clip_joint_count", clip, "clip", out_joints, [](const c2g2_clip& c) { return c.result.joints; });
}

C2G2_API c2g2_status c2g2_clip_report(const c2g2_clip* clip, const char** out_text) {
  return get_property("c2g2_clip_report", clip, "clip", out_text, [](const c2g2_clip& c) { return c.report.c_str(); });
}

C2G2_API c2g2_status c2g2_clip_sample_pose(const c2g2_clip* clip, double time_s, int32_t playback, float* rotations,
                                           size_t rotations_capacity, float* translations,
                                           size_t translations_capacity) {
  return guarded("c2g2_clip_sample_pose", [&] {
    require_handle(clip, "clip");
    require(rotations, "rotations");
    require_range(playback, C2G2_PLAYBACK_CLAMP, C2G2_PLAYBACK_LOOP, "playback (C2G2_PLAYBACK_CLAMP or C2G2_PLAYBACK_LOOP)");
    if (!std::isfinite(time_s)) fail(ErrorCode::kInvalidArgument, "time_s is not a finite number");
    const RetargetResult& r = clip->result;
    const size_t joints = size_t(r.joints);
    check_pose_buffers(joints, rotations_capacity, translations, translations_capacity);
    if (r.frames == 0) fail(ErrorCode::kInvalidArgument, "the clip has no frames");
    const FramePair p = frames_at(r, time_s, playback);
    for (size_t j = 0; j < joints; ++j)
      write_joint_pose(j, glm::normalize(glm::slerp(r.rotation(p.a, int(j)), r.rotation(p.b, int(j)), p.t)),
                       glm::mix(r.translation(p.a, int(j)), r.translation(p.b, int(j)), p.t), rotations, translations);
  });
}

C2G2_API c2g2_status c2g2_clip_export_file(const c2g2_clip* clip, const char* path, const c2g2_export_options* options) {
  return guarded("c2g2_clip_export_file", [&] {
    require_handle(clip, "clip");
    require(path, "path");
    const AnimationExportOptions o = export_options_from(options);
    if (!is_retarget_output(path))
      fail(ErrorCode::kInvalidArgument, std::string(path) + ": the output must end in .glb, .gltf or .bvh");
    const std::string p = path;
    std::string tail = p.substr(p.size() - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const bool bvh = tail == ".bvh";  // is_retarget_output() guarantees 4+ characters
    if (bvh)
      write_file_atomic(p, encode_character_bvh(clip->character->skeleton, clip->result, clip->map.metres_per_unit));
    else
      write_gltf_document(p, animated_document(*clip, o));
  });
}

C2G2_API c2g2_status c2g2_clip_encode_glb(const c2g2_clip* clip, const c2g2_export_options* options, void* dst,
                                          size_t capacity, size_t* written) {
  return guarded("c2g2_clip_encode_glb", [&] {
    require_handle(clip, "clip");
    require(written, "written");
    copy_bytes_out(encode_glb(animated_document(*clip, export_options_from(options)), "."), dst, capacity, written,
                   "the .glb");
  });
}

C2G2_API c2g2_status c2g2_clip_export_preview_png(const c2g2_clip* clip, const char* path, const int64_t* frames,
                                                  size_t frame_count) {
  return guarded("c2g2_clip_export_preview_png", [&] {
    require_handle(clip, "clip");
    require(path, "path");
    PreviewOptions preview;
    if (frame_count) preview.frames.assign(require(frames, "frames"), frames + frame_count);
    write_file_atomic(path, encode_png(render_preview(clip->character->skeleton, clip->map, clip->result, preview)));
  });
}

C2G2_API c2g2_status c2g2_motion_export_ted_bvh(const c2g2_motion* motion, const char* path) {
  return guarded("c2g2_motion_export_ted_bvh", [&] {
    require_handle(motion, "motion");
    require(path, "path");
    motion->motion.validate("motion");
    write_file_atomic(path, encode_ted_bvh(motion->motion));
  });
}

}  // extern "C"
