#include "app/take_preview.h"

#include <algorithm>

#include "render/sdk_sources.h"

namespace c2g2::viewer {

std::unique_ptr<CharacterPreview> load_character_preview(const std::string& path) {
  auto preview = std::make_unique<CharacterPreview>();
  preview->path = path;
  preview->character = load_character(path);
  preview->joint_names = character_joint_names(preview->character.get());
  preview->body_capsules = character_body_capsules(preview->character.get());
  preview->map_summary = map_detection_summary(preview->character.get());
  // A file is drawn as read from disk by the SDK's own glTF reader; the
  // mannequin is made inside the SDK, so only its .glb crosses the C ABI.
  if (path.empty()) {
    const std::vector<std::uint8_t> glb = encode_character_glb(preview->character.get());
    preview->mesh =
        std::make_shared<const CharacterModel>(CharacterModel::load_glb(glb.data(), glb.size(), "the built-in mannequin"));
  } else {
    preview->mesh = std::make_shared<const CharacterModel>(CharacterModel::load_file(path));
  }
  return preview;
}

TakePreview& TakePreviewCache::get(const Take& take, const CharacterPreview& character) {
  auto found = previews_.find(take.id);
  if (found != previews_.end()) return found->second;
  TakePreview preview;
  preview.clip = retarget(character.character, nullptr, take.unit);
  preview.unit = stick_figure_motion(take.unit.get());
  if (take.real) preview.real = stick_figure_motion(take.real.get());
  return previews_.emplace(take.id, std::move(preview)).first->second;
}

void TakePreviewCache::keep_only(const std::vector<Take>& takes) {
  for (auto it = previews_.begin(); it != previews_.end();) {
    const bool kept = std::any_of(takes.begin(), takes.end(), [&](const Take& t) { return t.id == it->first; });
    it = kept ? std::next(it) : previews_.erase(it);
  }
}

}  // namespace c2g2::viewer
