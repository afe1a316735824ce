#include "app/take_preview.h"

#include <algorithm>

#include "render/sdk_sources.h"

namespace c2g2::viewer {

std::unique_ptr<CharacterPreview> load_character_preview(const std::string& path) {
  auto preview = std::make_unique<CharacterPreview>();
  preview->path = path;
  preview->character = load_character(path);
  preview->joint_names = character_joint_names(preview->character.get());
  size_t size = 0;
  check(c2g2_character_encode_glb(preview->character.get(), nullptr, 0, &size), "c2g2_character_encode_glb");
  std::vector<uint8_t> glb(size);
  check(c2g2_character_encode_glb(preview->character.get(), glb.data(), glb.size(), &size), "c2g2_character_encode_glb");
  preview->mesh = std::make_shared<const CharacterModel>(
      CharacterModel::load_glb(glb.data(), glb.size(), path.empty() ? "the built-in mannequin" : path));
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
