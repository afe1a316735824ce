// c2g2_plugin.hpp: the C++17 wrapper of c2g2_plugin.h, in the style of
// c2g2.hpp (move-only owners, c2g2::Error, std::vector results).
//
//   c2g2::Character hero = c2g2::Character::mannequin();
//   c2g2::Clip clip = c2g2::retarget(hero, take.unit);
//   std::vector<float> rotations, translations;
//   each engine frame: clip.sample_pose(t, C2G2_PLAYBACK_LOOP, rotations, translations);
//   clip.export_file("hero_talking.glb");
#ifndef C2G2_C2G2_PLUGIN_HPP
#define C2G2_C2G2_PLUGIN_HPP

#include <string>
#include <vector>

#include "c2g2/c2g2.hpp"
#include "c2g2/c2g2_plugin.h"

namespace c2g2 {
inline namespace cxx {

// check_abi and the plugin's structs (static for the same reason).
static inline void check_plugin_abi() { check(c2g2_plugin_check_abi_structs_()); }

// c2g2_retarget_options / c2g2_export_options / c2g2_character_load_options at their defaults.
struct RetargetOptions : c2g2_retarget_options {
  RetargetOptions() noexcept : c2g2_retarget_options() { c2g2_retarget_options_init(this); }
};
struct ExportOptions : c2g2_export_options {
  ExportOptions() noexcept : c2g2_export_options() { c2g2_export_options_init(this); }
};
struct CharacterLoadOptions : c2g2_character_load_options {
  CharacterLoadOptions() noexcept : c2g2_character_load_options() { c2g2_character_load_options_init(this); }
};

namespace detail {
// The strings of an indexed list: count(owner..., &n), name(owner..., i, &name).
template <typename Count, typename Name>
std::vector<std::string> names(Count&& count, Name&& name) {
  int32_t n = 0;
  check(count(&n));
  std::vector<std::string> out;
  out.reserve(size_t(n > 0 ? n : 0));
  for (int32_t i = 0; i < n; ++i) {
    const char* value = nullptr;
    check(name(i, &value));
    out.push_back(text(value));
  }
  return out;
}
}  // namespace detail

class Character;

inline std::vector<std::string> retarget_presets() {
  return detail::names([](int32_t* n) { return c2g2_retarget_preset_count(n); },
                       [](int32_t i, const char** name) { return c2g2_retarget_preset_name(i, name); });
}

class RetargetMap : public detail::Handle<c2g2_retarget_map, c2g2_retarget_map_destroy> {
 public:
  using Handle::Handle;

  static RetargetMap preset(const std::string& name) {
    return detail::make<RetargetMap>(c2g2_retarget_map_from_preset, name.c_str());
  }
  static RetargetMap load_file(const std::string& path) {
    return detail::make<RetargetMap>(c2g2_retarget_map_load_file, path.c_str());
  }
  static RetargetMap decode(const std::string& json, const char* label = nullptr) {
    return detail::make<RetargetMap>(c2g2_retarget_map_decode, json.data(), json.size(), label);
  }
  // From the character's structure and joint names.
  static RetargetMap detect(const Character& character);

  std::string name() const { return detail::text(detail::value(c2g2_retarget_map_name, get())); }
  // Detected maps only (c2g2::Error otherwise).
  double detection_confidence() const { return detail::value(c2g2_retarget_map_detection_confidence, get()); }
  // The detection report as JSON (assets_schema/retarget_detection.schema.json).
  std::string detection_report() const {
    std::vector<char> text = detail::query_then_fill<char>([&](char* dst, size_t capacity, size_t* written) {
      return c2g2_retarget_map_detection_report(get(), dst, capacity, written);
    });
    return std::string(text.data(), text.empty() ? 0 : text.size() - 1);
  }
};

class Character : public detail::Handle<c2g2_character, c2g2_character_destroy> {
 public:
  using Handle::Handle;

  static Character load_file(const std::string& path, const CharacterLoadOptions& options = CharacterLoadOptions()) {
    return detail::make<Character>(c2g2_character_load_file_with_options, path.c_str(), &options);
  }
  static Character load_glb(const void* data, size_t size, const char* label = nullptr) {
    return detail::make<Character>(c2g2_character_load_glb, data, size, label);
  }
  static Character mannequin(bool with_mesh = true) {
    return detail::make<Character>(c2g2_character_create_mannequin, with_mesh ? 1 : 0);
  }

  int32_t joint_count() const { return detail::value(c2g2_character_joint_count, get()); }
  std::vector<std::string> joint_names() const {
    return detail::names([&](int32_t* n) { return c2g2_character_joint_count(get(), n); },
                         [&](int32_t i, const char** name) { return c2g2_character_joint_name(get(), i, name); });
  }
  int32_t joint_parent(int32_t joint) const {
    int32_t parent = -1;
    check(c2g2_character_joint_parent(get(), joint, &parent));
    return parent;
  }
  int32_t find_joint(const std::string& name) const {
    int32_t joint = -1;
    check(c2g2_character_find_joint(get(), name.c_str(), &joint));
    return joint;
  }
  std::vector<std::string> clip_names() const {
    return detail::names([&](int32_t* n) { return c2g2_character_clip_count(get(), n); },
                         [&](int32_t i, const char** name) { return c2g2_character_clip_name(get(), i, name); });
  }
  std::vector<uint8_t> encode_glb() const {
    return detail::query_then_fill<uint8_t>([&](uint8_t* dst, size_t capacity, size_t* written) {
      return c2g2_character_encode_glb(get(), dst, capacity, written);
    });
  }
  // The character's bone lengths as a speaker reference for Session::set_reference.
  // `map` null: detected.
  std::vector<float> speaker_reference(const Model& model, const RetargetMap* map = nullptr,
                                       bool normalize = true) const {
    return detail::query_then_fill<float>([&](float* dst, size_t capacity, size_t* written) {
      return c2g2_character_speaker_reference(get(), map ? map->get() : nullptr, model.get(), normalize ? 1 : 0, dst,
                                              capacity, written);
    });
  }
};

inline RetargetMap RetargetMap::detect(const Character& character) {
  return detail::make<RetargetMap>(c2g2_retarget_map_detect, character.get());
}

class Clip : public detail::Handle<c2g2_clip, c2g2_clip_destroy> {
 public:
  using Handle::Handle;

  int64_t frame_count() const { return detail::value(c2g2_clip_frame_count, get()); }
  double fps() const { return detail::value(c2g2_clip_fps, get()); }
  double duration() const { return detail::value(c2g2_clip_duration, get()); }
  int32_t joint_count() const { return detail::value(c2g2_clip_joint_count, get()); }
  std::string report() const { return detail::text(detail::value(c2g2_clip_report, get())); }

  // The local pose at `time_s`: joints × 4 rotation floats (x, y, z, w) and
  // joints × 3 translation floats. The vectors are resized, so reusing them
  // every engine frame allocates nothing after the first.
  void sample_pose(double time_s, int32_t playback, std::vector<float>& rotations,
                   std::vector<float>& translations) const {
    const size_t joints = size_t(joint_count());
    rotations.resize(4 * joints);
    translations.resize(3 * joints);
    check(c2g2_clip_sample_pose(get(), time_s, playback, rotations.data(), rotations.size(), translations.data(),
                                translations.size()));
  }

  void export_file(const std::string& path, const ExportOptions& options = ExportOptions()) const {
    check(c2g2_clip_export_file(get(), path.c_str(), &options));
  }
  std::vector<uint8_t> encode_glb(const ExportOptions& options = ExportOptions()) const {
    return detail::query_then_fill<uint8_t>([&](uint8_t* dst, size_t capacity, size_t* written) {
      return c2g2_clip_encode_glb(get(), &options, dst, capacity, written);
    });
  }
  // Empty `frames`: four frames spread over the take.
  void export_preview_png(const std::string& path, const std::vector<int64_t>& frames = {}) const {
    check(c2g2_clip_export_preview_png(get(), path.c_str(), frames.empty() ? nullptr : frames.data(), frames.size()));
  }
};

// `motion` on `character`; `map` null: detected (RetargetMap::detect).
inline Clip retarget(const Character& character, const Motion& motion,
                     const RetargetOptions& options = RetargetOptions(),
                     const RetargetMap* map = nullptr) {
  return detail::make<Clip>(c2g2_retarget, character.get(), map ? map->get() : nullptr, motion.get(), &options);
}

inline void export_ted_bvh(const Motion& motion, const std::string& path) {
  check(c2g2_motion_export_ted_bvh(motion.get(), path.c_str()));
}

}  // namespace cxx
}  // namespace c2g2

#endif  // C2G2_C2G2_PLUGIN_HPP
