#include "retarget/retarget_presets.h"

#include "core/error.h"

namespace c2g2 {

std::vector<std::string> retarget_preset_names() {
  std::vector<std::string> out;
  for (const auto& p : detail::embedded_retarget_presets()) out.push_back(p.name);
  return out;
}

RetargetMap retarget_preset(const std::string& name) {
  std::string known;
  for (const auto& p : detail::embedded_retarget_presets()) {
    if (name == p.name) return parse_retarget_map(nlohmann::json::parse(p.json), std::string("preset ") + p.name);
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  fail(ErrorCode::kInvalidArgument, "unknown retarget preset '" + name + "' (known: " + known + ")");
}

}  // namespace c2g2
