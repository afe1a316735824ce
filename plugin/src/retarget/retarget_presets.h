// The retarget map presets of assets_schema/retarget_maps/, compiled into the
// library by plugin/embed_presets.cmake.
#pragma once

#include <string>
#include <vector>

#include "retarget/retarget_map.h"

namespace c2g2 {

namespace detail {
struct EmbeddedPreset {
  const char* name;
  const char* json;
};
const std::vector<EmbeddedPreset>& embedded_retarget_presets();
}  // namespace detail

std::vector<std::string> retarget_preset_names();
// Throws kInvalidArgument listing the presets when `name` is not one.
RetargetMap retarget_preset(const std::string& name);

}  // namespace c2g2
