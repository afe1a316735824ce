// What the viewport needs to show takes on a character: the character's mesh
// and joint names, and per take its retargeted clip and stick-figure joints.
// Retargeting a take costs milliseconds, so each take is prepared once per
// character and kept until the character changes.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/document.h"
#include "document/sdk_handles.h"
#include "render/character_model.h"
#include "render/stick_figure.h"

namespace c2g2::viewer {

struct CharacterPreview {
  std::string path;  // "" = the built-in mannequin
  CharacterHandle character;
  std::shared_ptr<const CharacterModel> mesh;
  std::vector<std::string> joint_names;
  std::vector<c2g2_body_capsule> body_capsules;  // what retargeting keeps the hands out of
  std::string map_summary;                        // how its map was detected
};

// Loads `path` ("" = the mannequin) through the SDK and its mesh for drawing.
// Throws std::runtime_error naming the file.
std::unique_ptr<CharacterPreview> load_character_preview(const std::string& path);

struct TakePreview {
  ClipHandle clip;              // the take's unit motion on the character
  StickFigureMotion unit;       // the generated skeleton
  std::optional<StickFigureMotion> real;  // the real-length output, when the take has one
};

class TakePreviewCache {
 public:
  // The preview of `take` on `character`, made on first use.
  TakePreview& get(const Take& take, const CharacterPreview& character);
  // Forgets every take (the character changed).
  void clear() { previews_.clear(); }
  // Forgets takes the document no longer has.
  void keep_only(const std::vector<Take>& takes);

 private:
  std::map<TakeId, TakePreview> previews_;
};

}  // namespace c2g2::viewer
