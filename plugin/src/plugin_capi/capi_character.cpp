// c2g2_character_*: characters from glTF files, from memory, or the built-in
// mannequin, and their joints and clips.
#include <cstring>
#include <string>

#include "c2g2/c2g2_plugin.h"
#include "capi/capi_buffers.h"
#include "capi/capi_structs.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "plugin_capi/plugin_handles.h"
#include "gltf/gltf_document.h"
#include "mannequin/mannequin.h"
#include "retarget/body_capsules.h"
#include "retarget/speaker_reference.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

c2g2_character* new_character_handle(GltfCharacter character) {
  auto* handle = new c2g2_character;
  handle->character = std::make_shared<const GltfCharacter>(std::move(character));
  return handle;
}

void require_index(int64_t index, int64_t count, const char* name) {
  if (index < 0 || index >= count)
    fail(ErrorCode::kInvalidArgument, std::string(name) + " " + std::to_string(index) + " is out of range (there are " +
                                          std::to_string(count) + ")");
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_character_load_file(const char* path, c2g2_character** out_character) {
  return c2g2_character_load_file_with_options(path, nullptr, out_character);
}

C2G2_API void c2g2_character_load_options_init(c2g2_character_load_options* options) {
  if (!options) return;
  std::memset(options, 0, sizeof *options);
  options->struct_size = sizeof *options;
}

C2G2_API c2g2_status c2g2_character_load_file_with_options(const char* path, const c2g2_character_load_options* options,
                                                           c2g2_character** out_character) {
  return guarded("c2g2_character_load_file_with_options", [&] {
    require(path, "path");
    require(out_character, "out_character");
    c2g2_character_load_options o;
    c2g2_character_load_options_init(&o);
    if (options) o = read_struct(*options, o, C2G2_STRUCT_CHARACTER_LOAD_OPTIONS, "options");
    GltfReadOptions read;
    read.allow_outside_folder = o.allow_outside_uris != 0;
    *out_character = new_character_handle(read_gltf_character(path, read));
  });
}

C2G2_API c2g2_status c2g2_character_load_glb(const void* data, size_t size, const char* label,
                                             c2g2_character** out_character) {
  return guarded("c2g2_character_load_glb", [&] {
    require(data, "data");
    require(out_character, "out_character");
    const std::string name = label ? label : "glb buffer";
    GltfDocument doc = decode_glb(std::string(static_cast<const char*>(data), size), name);
    *out_character = new_character_handle(load_gltf_character(std::move(doc), name));
  });
}

C2G2_API c2g2_status c2g2_character_create_mannequin(int32_t with_mesh, c2g2_character** out_character) {
  return guarded("c2g2_character_create_mannequin", [&] {
    require(out_character, "out_character");
    *out_character = new_character_handle(default_character(with_mesh != 0));
  });
}

C2G2_API void c2g2_character_destroy(c2g2_character* character) { destroy_handle(character); }

C2G2_API c2g2_status c2g2_character_joint_count(const c2g2_character* character, int32_t* out_joints) {
  return get_property("c2g2_character_joint_count", character, "character", out_joints,
                      [](const c2g2_character& c) { return c.character->skeleton.joint_count(); });
}

C2G2_API c2g2_status c2g2_character_joint_name(const c2g2_character* character, int32_t joint, const char** out_name) {
  return guarded("c2g2_character_joint_name", [&] {
    require_handle(character, "character");
    require(out_name, "out_name");
    const CharacterSkeleton& s = character->character->skeleton;
    require_index(joint, s.joint_count(), "joint");
    *out_name = s.joints[size_t(joint)].name.c_str();
  });
}

C2G2_API c2g2_status c2g2_character_joint_parent(const c2g2_character* character, int32_t joint, int32_t* out_parent) {
  return guarded("c2g2_character_joint_parent", [&] {
    require_handle(character, "character");
    require(out_parent, "out_parent");
    const CharacterSkeleton& s = character->character->skeleton;
    require_index(joint, s.joint_count(), "joint");
    *out_parent = s.joints[size_t(joint)].parent;
  });
}

C2G2_API c2g2_status c2g2_character_find_joint(const c2g2_character* character, const char* name, int32_t* out_joint) {
  return guarded("c2g2_character_find_joint", [&] {
    require_handle(character, "character");
    require(name, "name");
    require(out_joint, "out_joint");
    const auto joint = character->character->skeleton.find(name);
    if (!joint)
      fail(ErrorCode::kInvalidArgument, character->character->label + " has no joint named '" + std::string(name) + "'");
    *out_joint = *joint;
  });
}

C2G2_API c2g2_status c2g2_character_encode_glb(const c2g2_character* character, void* dst, size_t capacity,
                                               size_t* written) {
  return guarded("c2g2_character_encode_glb", [&] {
    require_handle(character, "character");
    require(written, "written");
    copy_bytes_out(encode_glb(character->character->document, "."), dst, capacity, written, "the .glb");
  });
}

C2G2_API c2g2_status c2g2_character_clip_count(const c2g2_character* character, int32_t* out_clips) {
  return get_property("c2g2_character_clip_count", character, "character", out_clips,
                      [](const c2g2_character& c) { return static_cast<int32_t>(c.character->clips.size()); });
}

C2G2_API c2g2_status c2g2_character_clip_name(const c2g2_character* character, int32_t clip, const char** out_name) {
  return guarded("c2g2_character_clip_name", [&] {
    require_handle(character, "character");
    require(out_name, "out_name");
    require_index(clip, int64_t(character->character->clips.size()), "clip");
    *out_name = character->character->clips[size_t(clip)].name.c_str();
  });
}

C2G2_API c2g2_status c2g2_character_speaker_reference(const c2g2_character* character, const c2g2_retarget_map* map,
                                                      const c2g2_model* model, int32_t normalize, float* dst,
                                                      size_t capacity, size_t* written) {
  return guarded("c2g2_character_speaker_reference", [&] {
    require_handle(character, "character");
    if (map) require_handle(map, "map");
    require_handle(model, "model");
    const GltfCharacter& ch = *character->character;
    const BoundRetargetMap bound =
        bind_retarget_map(map ? map->map : detect_retarget_map(ch.skeleton), ch.skeleton, &ch.document.json, ch.label);
    const GestureModel& m = *model->model;
    copy_out(character_speaker_reference(ch.skeleton, bound, skeleton_spec(m.skeleton()), m.manifest().mean_dir_vec,
                                         normalize != 0),
             dst, capacity, written, "the speaker reference");
  });
}

C2G2_API c2g2_status c2g2_character_body_capsules(const c2g2_character* character, const c2g2_retarget_map* map,
                                                  c2g2_body_capsule* dst, size_t capacity, size_t* written) {
  return guarded("c2g2_character_body_capsules", [&] {
    require_handle(character, "character");
    if (map) require_handle(map, "map");
    const GltfCharacter& ch = *character->character;
    const BoundRetargetMap bound =
        bind_retarget_map(map ? map->map : detect_retarget_map(ch.skeleton), ch.skeleton, &ch.document.json, ch.label);
    const BodyCapsules body = fit_body_capsules(ch, bound);
    std::vector<glm::dquat> rot;
    std::vector<glm::dvec3> pos;
    ch.skeleton.rest_pose(rot, pos);
    std::vector<c2g2_body_capsule> out;
    auto add = [&](const Capsule& c, int32_t part, int32_t side) {
      const PlacedCapsule placed = place(c, rot, pos);
      c2g2_body_capsule b{};
      b.joint = c.joint;
      b.part = part;
      b.side = side;
      b.ax = float(placed.a.x), b.ay = float(placed.a.y), b.az = float(placed.a.z);
      b.bx = float(placed.b.x), b.by = float(placed.b.y), b.bz = float(placed.b.z);
      b.radius = float(c.radius);
      out.push_back(b);
    };
    for (const Capsule& c : body.torso) add(c, C2G2_BODY_PART_TORSO, 0);
    if (body.head) add(*body.head, C2G2_BODY_PART_HEAD, 0);
    for (int side = 0; side < 2; ++side) {
      const ArmCapsules& arm = body.arms[side];
      if (arm.upper) add(*arm.upper, C2G2_BODY_PART_UPPER_ARM, side + 1);
      if (arm.forearm) add(*arm.forearm, C2G2_BODY_PART_FOREARM, side + 1);
      if (arm.hand) add(*arm.hand, C2G2_BODY_PART_HAND, side + 1);
    }
    copy_out(out, dst, capacity, written, "the body capsules");
  });
}

}  // extern "C"
