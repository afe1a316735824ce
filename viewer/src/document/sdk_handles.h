// Owning C++ handles for the SDK's C objects, and the one way the viewer turns
// a failed C call into an exception. Immutable objects (model, motion,
// character, retarget map, clip) are shared: the document, the renderer and
// the worker thread may all hold the same one. A session is mutable and used
// by one thread at a time, so it is uniquely owned.
#pragma once

#include <memory>
#include <string>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"

namespace c2g2::viewer {

// Throws std::runtime_error("<what>: <c2g2_last_error_message()>") unless
// `status` is C2G2_OK. Call it on the thread that made the failing call.
void check(c2g2_status status, const std::string& what);

using ModelHandle = std::shared_ptr<const c2g2_model>;
using MotionHandle = std::shared_ptr<const c2g2_motion>;
using CharacterHandle = std::shared_ptr<const c2g2_character>;
using RetargetMapHandle = std::shared_ptr<const c2g2_retarget_map>;
using ClipHandle = std::shared_ptr<const c2g2_clip>;

struct SessionDeleter {
  void operator()(c2g2_session* session) const { c2g2_session_destroy(session); }
};
using SessionHandle = std::unique_ptr<c2g2_session, SessionDeleter>;

// Take ownership of an object a C call returned (nullptr gives an empty handle).
ModelHandle adopt(c2g2_model* model);
MotionHandle adopt(c2g2_motion* motion);
CharacterHandle adopt(c2g2_character* character);
RetargetMapHandle adopt(c2g2_retarget_map* map);
ClipHandle adopt(c2g2_clip* clip);
SessionHandle adopt(c2g2_session* session);

ModelHandle load_model(const std::string& pack_dir);
SessionHandle create_session(const ModelHandle& model);
// .json or .c2m.
MotionHandle read_motion(const std::string& path);
// A .glb / .gltf file; an empty path gives the built-in mannequin (with mesh).
CharacterHandle load_character(const std::string& path);
// `map` may be empty: the map is then detected from the character's joint names.
ClipHandle retarget(const CharacterHandle& character, const RetargetMapHandle& map, const MotionHandle& motion);

}  // namespace c2g2::viewer
