#include "document/sdk_handles.h"

#include <stdexcept>

namespace c2g2::viewer {

void check(c2g2_status status, const std::string& what) {
  if (status == C2G2_OK) return;
  const char* message = c2g2_last_error_message();
  throw std::runtime_error(what + ": " + (message && *message ? message : c2g2_status_string(status)));
}

ModelHandle adopt(c2g2_model* model) { return ModelHandle(model, c2g2_model_destroy); }
MotionHandle adopt(c2g2_motion* motion) { return MotionHandle(motion, c2g2_motion_destroy); }
CharacterHandle adopt(c2g2_character* character) { return CharacterHandle(character, c2g2_character_destroy); }
RetargetMapHandle adopt(c2g2_retarget_map* map) { return RetargetMapHandle(map, c2g2_retarget_map_destroy); }
ClipHandle adopt(c2g2_clip* clip) { return ClipHandle(clip, c2g2_clip_destroy); }
SessionHandle adopt(c2g2_session* session) { return SessionHandle(session); }

ModelHandle load_model(const std::string& pack_dir) {
  c2g2_model* model = nullptr;
  check(c2g2_model_load_from_file(pack_dir.c_str(), &model), "loading model pack " + pack_dir);
  return adopt(model);
}

SessionHandle create_session(const ModelHandle& model) {
  if (!model) throw std::runtime_error("creating a generation session: no model is loaded");
  c2g2_session* session = nullptr;
  check(c2g2_session_create(model.get(), &session), "creating a generation session");
  return adopt(session);
}

MotionHandle read_motion(const std::string& path) {
  c2g2_motion* motion = nullptr;
  check(c2g2_motion_read_file(path.c_str(), &motion), "reading motion " + path);
  return adopt(motion);
}

CharacterHandle load_character(const std::string& path) {
  c2g2_character* character = nullptr;
  if (path.empty())
    check(c2g2_character_create_mannequin(1, &character), "creating the built-in mannequin");
  else
    check(c2g2_character_load_file(path.c_str(), &character), "loading character " + path);
  return adopt(character);
}

ClipHandle retarget(const CharacterHandle& character, const RetargetMapHandle& map, const MotionHandle& motion) {
  if (!character || !motion) throw std::runtime_error("retargeting: no character or no motion");
  c2g2_clip* clip = nullptr;
  check(c2g2_retarget(character.get(), map.get(), motion.get(), nullptr, &clip), "retargeting the take");
  return adopt(clip);
}

}  // namespace c2g2::viewer
