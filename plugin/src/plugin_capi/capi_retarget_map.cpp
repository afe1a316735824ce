// c2g2_retarget_map_* and the presets: maps from files, memory, the
// compiled-in presets, or detected from a character's structure and joint
// names (with the detection's confidence and report).
#include <string>
#include <vector>

#include "c2g2/c2g2_plugin.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "io/json_document.h"
#include "plugin_capi/plugin_handles.h"
#include "retarget/retarget_presets.h"

using namespace c2g2;
using namespace c2g2::capi;

namespace {

c2g2_retarget_map* new_map_handle(RetargetMap map) {
  auto* handle = new c2g2_retarget_map;
  handle->map = std::move(map);
  return handle;
}

const MapDetection& detection_of(const c2g2_retarget_map* map) {
  require_handle(map, "map");
  if (!map->map.detection)
    fail(ErrorCode::kInvalidArgument, "map '" + map->map.name +
                                          "' was not detected (a preset, file or buffer): only maps from "
                                          "c2g2_retarget_map_detect have a detection");
  return *map->map.detection;
}

// Stable storage for the names handed out.
const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = retarget_preset_names();
  return names;
}

}  // namespace

extern "C" {

C2G2_API c2g2_status c2g2_retarget_preset_count(int32_t* out_presets) {
  return guarded("c2g2_retarget_preset_count", [&] {
    *require(out_presets, "out_presets") = static_cast<int32_t>(preset_names().size());
  });
}

C2G2_API c2g2_status c2g2_retarget_preset_name(int32_t preset, const char** out_name) {
  return guarded("c2g2_retarget_preset_name", [&] {
    require(out_name, "out_name");
    require_range(preset, 0, int64_t(preset_names().size()) - 1, "preset");
    *out_name = preset_names()[size_t(preset)].c_str();
  });
}

C2G2_API c2g2_status c2g2_retarget_map_from_preset(const char* name, c2g2_retarget_map** out_map) {
  return guarded("c2g2_retarget_map_from_preset", [&] {
    require(name, "name");
    require(out_map, "out_map");
    *out_map = new_map_handle(retarget_preset(name));
  });
}

C2G2_API c2g2_status c2g2_retarget_map_load_file(const char* path, c2g2_retarget_map** out_map) {
  return guarded("c2g2_retarget_map_load_file", [&] {
    require(path, "path");
    require(out_map, "out_map");
    *out_map = new_map_handle(read_retarget_map(path));
  });
}

C2G2_API c2g2_status c2g2_retarget_map_decode(const char* json, size_t size, const char* label,
                                              c2g2_retarget_map** out_map) {
  return guarded("c2g2_retarget_map_decode", [&] {
    require(json, "json");
    require(out_map, "out_map");
    const std::string name = label ? label : "retarget map buffer";
    if (size > RetargetMap::kMaxFileBytes)
      fail(ErrorCode::kInvalidArgument, name + ": " + std::to_string(size) + " bytes is larger than a retarget map may be");
    *out_map = new_map_handle(parse_retarget_map(parse_json_document(std::string_view(json, size), name), name));
  });
}

C2G2_API c2g2_status c2g2_retarget_map_detect(const c2g2_character* character, c2g2_retarget_map** out_map) {
  return guarded("c2g2_retarget_map_detect", [&] {
    require_handle(character, "character");
    require(out_map, "out_map");
    *out_map = new_map_handle(detect_retarget_map(character->character->skeleton));
  });
}

C2G2_API void c2g2_retarget_map_destroy(c2g2_retarget_map* map) { destroy_handle(map); }

C2G2_API c2g2_status c2g2_retarget_map_name(const c2g2_retarget_map* map, const char** out_name) {
  return get_property("c2g2_retarget_map_name", map, "map", out_name,
                      [](const c2g2_retarget_map& m) { return m.map.name.c_str(); });
}

C2G2_API c2g2_status c2g2_retarget_map_detection_confidence(const c2g2_retarget_map* map, double* out_confidence) {
  return guarded("c2g2_retarget_map_detection_confidence", [&] {
    require(out_confidence, "out_confidence");
    *out_confidence = detection_of(map).confidence;
  });
}

C2G2_API c2g2_status c2g2_retarget_map_detection_report(const c2g2_retarget_map* map, char* dst, size_t capacity,
                                                        size_t* written) {
  return guarded("c2g2_retarget_map_detection_report", [&] {
    const std::string text = detection_of(map).to_json().dump(2);
    copy_out(text.c_str(), text.size() + 1, dst, capacity, written, "the detection report");
  });
}

}  // extern "C"
