/*
 * c2g2_plugin.h: retargeting generated motion onto a character, glTF / BVH
 * export, and the character's pose at any time (for engines that play the
 * clip themselves). Part of the same library and conventions as c2g2.h:
 * status codes with a per-thread last error, out-params untouched on failure,
 * int32_t booleans, caller buffers with counts, *_destroy accepting NULL.
 *
 * USAGE
 *   c2g2_character* hero = NULL;
 *   c2g2_clip* clip = NULL;
 *   c2g2_character_load_file("hero.glb", &hero);
 *   c2g2_retarget(hero, NULL, take, NULL, &clip);   (map detected from the skeleton)
 *   each engine frame:
 *     c2g2_clip_sample_pose(clip, t, C2G2_PLAYBACK_LOOP, rotations, 4 * joints, translations, 3 * joints);
 *   c2g2_clip_export_file(clip, "hero_talking.glb", NULL);
 *
 * OBJECTS AND LIFETIMES
 *   c2g2_character     a rigged glTF humanoid (or the built-in mannequin): its
 *                      document, skeleton and clips. Immutable; shareable.
 *   c2g2_retarget_map  how the canonical humanoid bones are found in a skeleton
 *                      (a file, a preset, or detected). Immutable; shareable.
 *   c2g2_clip          a motion retargeted onto a character: local joint
 *                      rotations and translations per frame. Immutable;
 *                      shareable. It keeps its character alive.
 *   c2g2_pose_retargeter  puts single poses on a character as a game reads
 *                      them from a live stream; one per thread (it keeps the
 *                      last pose). It keeps its character alive.
 *   Immutable objects may be used by several threads at once.
 *
 * UNITS AND LAYOUT
 *   Joints in the character's own order (parents first); quaternions x, y, z, w
 *   (glTF order), normalised; translations in the character's scene units;
 *   times in seconds.
 */
#ifndef C2G2_C2G2_PLUGIN_H
#define C2G2_C2G2_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#include "c2g2/c2g2.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct c2g2_character c2g2_character;
typedef struct c2g2_retarget_map c2g2_retarget_map;
typedef struct c2g2_clip c2g2_clip;
typedef struct c2g2_pose_retargeter c2g2_pose_retargeter;

/* ---- Characters --------------------------------------------------------- */

/* A .glb or .gltf file (the first skin's joints; without a skin, every node).
 * A .gltf's buffer and image URIs must name regular files inside its folder;
 * C2G2_INVALID_ARGUMENT names the file and the URI otherwise. */
C2G2_API c2g2_status c2g2_character_load_file(const char* path, c2g2_character** out_character);
/* How a character file is read. Passed by pointer; initialise with
 * c2g2_character_load_options_init, then change fields. Fields are only ever
 * added at the end: a smaller (older) struct_size gets the defaults of the
 * fields it lacks. */
typedef struct c2g2_character_load_options {
  uint32_t struct_size;       /* sizeof(c2g2_character_load_options) */
  uint32_t reserved;          /* 0 */
  int32_t allow_outside_uris; /* 1: a .gltf's buffer and image URIs may name files outside its folder (absolute
                                 paths, `..`, links); default 0 refuses them. Only regular files are ever read. */
} c2g2_character_load_options;

C2G2_API void c2g2_character_load_options_init(c2g2_character_load_options* options);
/* As c2g2_character_load_file; `options` NULL: the defaults. */
C2G2_API c2g2_status c2g2_character_load_file_with_options(const char* path, const c2g2_character_load_options* options,
                                                           c2g2_character** out_character);
/* A .glb in memory (copied). `label` names it in messages (may be NULL). */
C2G2_API c2g2_status c2g2_character_load_glb(const void* data, size_t size, const char* label,
                                             c2g2_character** out_character);
/* The built-in 1.75 m mannequin (VRM 1.0 joint names, T-pose, metres, y up);
 * `with_mesh` 0 gives its skeleton only. */
C2G2_API c2g2_status c2g2_character_create_mannequin(int32_t with_mesh, c2g2_character** out_character);
C2G2_API void c2g2_character_destroy(c2g2_character* character);

C2G2_API c2g2_status c2g2_character_joint_count(const c2g2_character* character, int32_t* out_joints);
/* Owned by the character. */
C2G2_API c2g2_status c2g2_character_joint_name(const c2g2_character* character, int32_t joint, const char** out_name);
/* -1 for a root. */
C2G2_API c2g2_status c2g2_character_joint_parent(const c2g2_character* character, int32_t joint, int32_t* out_parent);
/* C2G2_INVALID_ARGUMENT naming the joint when the skeleton has none of that name. */
C2G2_API c2g2_status c2g2_character_find_joint(const c2g2_character* character, const char* name, int32_t* out_joint);
/* The character's own document as .glb bytes into `dst` (NULL to learn the
 * size in *written): mesh, skin and textures, for tools that draw it
 * (a .gltf's buffer and image files are embedded). */
C2G2_API c2g2_status c2g2_character_encode_glb(const c2g2_character* character, void* dst, size_t capacity,
                                               size_t* written);
/* The animations the file already has (usable as base clips). */
C2G2_API c2g2_status c2g2_character_clip_count(const c2g2_character* character, int32_t* out_clips);
C2G2_API c2g2_status c2g2_character_clip_name(const c2g2_character* character, int32_t clip, const char** out_name);

/* ---- Retarget maps ------------------------------------------------------ */

/* The compiled-in presets ("mixamo", "vrm", ...). Names are static. */
C2G2_API c2g2_status c2g2_retarget_preset_count(int32_t* out_presets);
C2G2_API c2g2_status c2g2_retarget_preset_name(int32_t preset, const char** out_name);
C2G2_API c2g2_status c2g2_retarget_map_from_preset(const char* name, c2g2_retarget_map** out_map);
/* A map file (assets_schema/retarget_map.schema.json). */
C2G2_API c2g2_status c2g2_retarget_map_load_file(const char* path, c2g2_retarget_map** out_map);
/* The same JSON from memory. */
C2G2_API c2g2_status c2g2_retarget_map_decode(const char* json, size_t size, const char* label,
                                              c2g2_retarget_map** out_map);
/* A map detected from the character's skeleton: its structure (hips where
 * the legs and spine branch, arms, hands and fingers by topology and rest-pose
 * geometry) and its joint names, which confirm or break ties. A skeleton
 * without usable names is mapped by structure alone. Read what was decided
 * with c2g2_retarget_map_detection_confidence / _report. */
C2G2_API c2g2_status c2g2_retarget_map_detect(const c2g2_character* character, c2g2_retarget_map** out_map);
C2G2_API void c2g2_retarget_map_destroy(c2g2_retarget_map* map);
/* Owned by the map. */
C2G2_API c2g2_status c2g2_retarget_map_name(const c2g2_retarget_map* map, const char** out_name);
/* How sure the detection of a c2g2_retarget_map_detect map is, 0..1: near 1
 * where names and structure agree on every bone; at most 0.75 for a map from
 * structure alone. C2G2_INVALID_ARGUMENT for a map from a preset, file or
 * buffer. */
C2G2_API c2g2_status c2g2_retarget_map_detection_confidence(const c2g2_retarget_map* map, double* out_confidence);
/* What detection decided and why, as JSON (assets_schema/retarget_detection.schema.json):
 * each bone's joint, found by name, structure or both, and the reason; the
 * conflicts between names and structure; notes on the whole rig. Written
 * NUL-terminated into `dst`; *written receives the size with the NUL (`dst`
 * NULL to learn it). C2G2_INVALID_ARGUMENT for a map that was not detected. */
C2G2_API c2g2_status c2g2_retarget_map_detection_report(const c2g2_retarget_map* map, char* dst, size_t capacity,
                                                        size_t* written);

/* ---- Retargeting -------------------------------------------------------- */

/* c2g2_retarget_options.proportions. AUTO is 0: the field sits where the
 * struct had padding before it was added, so a program built against the
 * older header (whose options were zeroed by c2g2_retarget_options_init)
 * gets the default. */
/* Fit the hands where the character's arms are more than 15% shorter for its
 * shoulders than the generated skeleton's (arm length per shoulder width 1.65;
 * the usual game character); characters of human proportions are left as
 * they were. */
#define C2G2_PROPORTIONS_AUTO 0
#define C2G2_PROPORTIONS_OFF 1 /* bone directions only */
#define C2G2_PROPORTIONS_ON 2  /* always fit */

/* Passed by pointer; initialise with c2g2_retarget_options_init, then change
 * fields. Fields are only ever added at the end: a smaller (older)
 * struct_size gets the defaults of the fields it lacks. */
typedef struct c2g2_retarget_options {
  uint32_t struct_size;  /* sizeof(c2g2_retarget_options) */
  uint32_t reserved;     /* 0 */
  const char* mask;      /* "full" (default, also for NULL), "upper", "arms", "hands", "head" */
  const char* base_clip; /* a clip of the character to layer over (idle, locomotion); NULL: rest pose */
  double weight;         /* how much of the gesture to blend in, [0, 1]; default 1 */
  /* 1 (default): keep the hands and forearms out of the torso, the head and
   * the other arm by turning the upper arm the least that clears them, eased
   * over the frames around each contact (capsules fitted to the skinned mesh,
   * or to the skeleton's proportions); the clip's report says how much was
   * corrected. 0: bone directions only. */
  int32_t body_correction;
  /* C2G2_PROPORTIONS_*: whether the hands are placed by the gesture's
   * positions relative to the shoulders, in shoulder widths, instead of by
   * copying bone directions (before the body correction). Default AUTO, also
   * for a struct_size that ends before this field. */
  int32_t proportions;
} c2g2_retarget_options;

C2G2_API void c2g2_retarget_options_init(c2g2_retarget_options* options);

/* Puts a motion (unit or real length, either TED skeleton) on the character.
 * `map` NULL: detected (as c2g2_retarget_map_detect). `options` NULL: the defaults. Errors
 * name the character and what is missing (e.g. no hips or hands found). */
C2G2_API c2g2_status c2g2_retarget(const c2g2_character* character, const c2g2_retarget_map* map,
                                   const c2g2_motion* motion, const c2g2_retarget_options* options,
                                   c2g2_clip** out_clip);
C2G2_API void c2g2_clip_destroy(c2g2_clip* clip);

C2G2_API c2g2_status c2g2_clip_frame_count(const c2g2_clip* clip, int64_t* out_frames);
C2G2_API c2g2_status c2g2_clip_fps(const c2g2_clip* clip, double* out_fps);
/* Time of the last frame, (frames - 1) / fps, as in the exported glTF. */
C2G2_API c2g2_status c2g2_clip_duration(const c2g2_clip* clip, double* out_seconds);
C2G2_API c2g2_status c2g2_clip_joint_count(const c2g2_clip* clip, int32_t* out_joints);
/* What the map matched, missed and noted, one item a line; unless proportions
 * were off, a line "proportions (...)" saying whether the hands were fitted
 * and how far they moved (shoulder widths); and with body correction a last
 * line saying how many frames it corrected and by how much. Owned by the clip. */
C2G2_API c2g2_status c2g2_clip_report(const c2g2_clip* clip, const char** out_text);

#define C2G2_PLAYBACK_CLAMP 0 /* before 0: the first frame; after the end: the last */
#define C2G2_PLAYBACK_LOOP 1  /* time wraps over the duration */

/* The local pose at `time_s`: frames interpolated (slerp for rotations,
 * linear for translations). `rotations` receives joints × 4 floats (x, y, z,
 * w), `translations` (may be NULL) joints × 3. Capacities in floats. */
C2G2_API c2g2_status c2g2_clip_sample_pose(const c2g2_clip* clip, double time_s, int32_t playback, float* rotations,
                                           size_t rotations_capacity, float* translations,
                                           size_t translations_capacity);

/* ---- The character as a speaker ---------------------------------------- */

/* The character's own bone lengths as a speaker reference for real-length
 * output (c2g2_session_set_reference): pose_dim real-length bone vectors of
 * the TED skeleton `skeleton` ("ted_expressive" or "ted_gesture") along the
 * model's mean pose, each as long as the matching bone chain of the
 * character's rest pose (found through `map`; NULL: detected). Bones the
 * character lacks (fingers, eyes) keep the skeleton's own proportions.
 * `normalize` 1 scales the result so its summed length equals the skeleton's
 * reconstruction lengths (spec §2.2), which keeps it in the range models are
 * trained on whatever the character's units; 0 keeps the character's units,
 * which must then be metres: a bone longer than 10 units is refused
 * (C2G2_INVALID_ARGUMENT), as c2g2_session_set_reference would refuse it. */
C2G2_API c2g2_status c2g2_character_speaker_reference(const c2g2_character* character, const c2g2_retarget_map* map,
                                                      const c2g2_model* model, int32_t normalize, float* dst,
                                                      size_t capacity, size_t* written);

/* ---- The body ------------------------------------------------------------ */

#define C2G2_BODY_PART_TORSO 0 /* one capsule per spine segment, hips to neck */
#define C2G2_BODY_PART_HEAD 1
#define C2G2_BODY_PART_UPPER_ARM 2
#define C2G2_BODY_PART_FOREARM 3
#define C2G2_BODY_PART_HAND 4

/* One capsule of the body that retargeting keeps the hands out of
 * (c2g2_retarget_options.body_correction): a segment with a radius, riding on
 * one joint. */
typedef struct c2g2_body_capsule {
  int32_t joint; /* the character joint it moves with */
  int32_t part;  /* C2G2_BODY_PART_* */
  int32_t side;  /* 0: the middle, 1: left, 2: right */
  /* the segment's ends a and b in the rest pose, in the scene's units */
  float ax;
  float ay;
  float az;
  float bx;
  float by;
  float bz;
  float radius; /* fitted to the skinned mesh, or from the shoulder span */
} c2g2_body_capsule;

/* The capsules of the character's body as the map binds it (`map` NULL:
 * detected): torso segments, head, and per arm upper arm, forearm and hand
 * (at most 16). `dst` NULL: only *written, the count. To draw one in a pose,
 * move its ends by the joint's posed world transform times the inverse of its
 * rest world transform. */
C2G2_API c2g2_status c2g2_character_body_capsules(const c2g2_character* character, const c2g2_retarget_map* map,
                                                  c2g2_body_capsule* dst, size_t capacity, size_t* written);

/* ---- Export ------------------------------------------------------------- */

/* A named instant of an exported animation: a live stream's event
 * (c2g2_stream_poll_event: "stroke", "speech_onset"), a dialogue cue. */
typedef struct c2g2_marker {
  double seconds;    /* from the animation's first frame: finite, 0 .. 24 h */
  const char* kind;  /* a word, 1 to 256 bytes of UTF-8 */
  const char* label; /* free text up to 256 bytes; NULL or "": none */
} c2g2_marker;

typedef struct c2g2_export_options {
  uint32_t struct_size;       /* sizeof(c2g2_export_options) */
  uint32_t reserved;          /* 0 */
  const char* animation_name; /* glTF animation name; NULL: "c2g2_gestures" */
  /* Markers written into the animation's extras ("c2g2_markers", sorted by
   * time; glTF and glb only): marker_count of them at `markers` (NULL with
   * 0), at most 100000. */
  const c2g2_marker* markers;
  size_t marker_count;
} c2g2_export_options;

C2G2_API void c2g2_export_options_init(c2g2_export_options* options);

/* .glb / .gltf (the character with the clip as a new animation) or .bvh (the
 * character skeleton), by extension, written atomically. `options` may be NULL. */
C2G2_API c2g2_status c2g2_clip_export_file(const c2g2_clip* clip, const char* path, const c2g2_export_options* options);
/* The .glb bytes into `dst` (NULL to learn the size in *written). */
C2G2_API c2g2_status c2g2_clip_encode_glb(const c2g2_clip* clip, const c2g2_export_options* options, void* dst,
                                          size_t capacity, size_t* written);
/* A PNG preview: the retargeted skeleton drawn from the front, one tile per
 * frame side by side. `frames` NULL (count 0): four frames spread over the take. */
C2G2_API c2g2_status c2g2_clip_export_preview_png(const c2g2_clip* clip, const char* path, const int64_t* frames,
                                                  size_t frame_count);
/* ---- Live poses ------------------------------------------------------------ */

/* Puts one pose at a time on a character: what a game thread does with each
 * pose it reads from a live stream (c2g2_stream_read_time). The map is bound
 * once (`map` NULL: detected, as c2g2_retarget_map_detect); `options` as c2g2_retarget,
 * except that a base clip is layered at its first frame. Errors name the
 * character and what is missing. */
C2G2_API c2g2_status c2g2_pose_retargeter_create(const c2g2_character* character, const c2g2_retarget_map* map,
                                                 const c2g2_retarget_options* options,
                                                 c2g2_pose_retargeter** out_retargeter);
C2G2_API void c2g2_pose_retargeter_destroy(c2g2_pose_retargeter* retargeter);
C2G2_API c2g2_status c2g2_pose_retargeter_joint_count(const c2g2_pose_retargeter* retargeter, int32_t* out_joints);
/* `unit_dirs`: one pose of unit direction vectors, `count` floats (126 for
 * TED Expressive, 27 for TED Gesture). `rotations` receives joints × 4 floats
 * (x, y, z, w), each in the hemisphere of the same joint's rotation in the
 * pose this retargeter gave before, so poses blend without flips;
 * `translations` (may be NULL) joints × 3. Capacities in floats. A pose with
 * non-finite values or absurd lengths is refused, as c2g2_retarget refuses
 * such motions. */
C2G2_API c2g2_status c2g2_pose_retargeter_apply(c2g2_pose_retargeter* retargeter, const float* unit_dirs,
                                                size_t count, float* rotations, size_t rotations_capacity,
                                                float* translations, size_t translations_capacity);

/* The inverse of apply: a pose of the character (`rotations`: joints × 4
 * floats, x, y, z, w, local, `rotations_count` floats; e.g. what an animator
 * posed) → `count` floats of unit direction vectors of the TED skeleton (126
 * for TED Expressive, 27 for TED Gesture) that retarget back onto it, for a
 * keyframe pin (c2g2_session_set_pin) or a stream's keyframe. Every bone the
 * map drives comes back as posed, except that the forearms' roll comes back
 * within a few degrees (it follows the palm, whose tilt along the hand no
 * pose shows); what the map does not drive keeps the skeleton's mean pose.
 * The hips' turn is taken as the character's frame. A rotation that is not
 * finite or has no length is refused (C2G2_INVALID_ARGUMENT). */
C2G2_API c2g2_status c2g2_pose_retargeter_capture(const c2g2_pose_retargeter* retargeter, const float* rotations,
                                                  size_t rotations_count, float* unit_dirs, size_t count);

/* The generated TED skeleton itself as BVH (no character). */
C2G2_API c2g2_status c2g2_motion_export_ted_bvh(const c2g2_motion* motion, const char* path);

/* C2G2_CHECK_ABI() with this header included also checks its structs. */
static inline c2g2_status c2g2_plugin_check_abi_structs_(void) {
  c2g2_status status = c2g2_check_abi_structs_();
  if (status == C2G2_OK)
    status = c2g2_check_struct_size(C2G2_STRUCT_RETARGET_OPTIONS, sizeof(c2g2_retarget_options));
  if (status == C2G2_OK) status = c2g2_check_struct_size(C2G2_STRUCT_EXPORT_OPTIONS, sizeof(c2g2_export_options));
  if (status == C2G2_OK)
    status = c2g2_check_struct_size(C2G2_STRUCT_CHARACTER_LOAD_OPTIONS, sizeof(c2g2_character_load_options));
  return status;
}
#undef C2G2_CHECK_ABI
#define C2G2_CHECK_ABI() c2g2_plugin_check_abi_structs_()

#ifdef __cplusplus
}
#endif

#endif /* C2G2_C2G2_PLUGIN_H */
