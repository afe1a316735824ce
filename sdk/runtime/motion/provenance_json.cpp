#include "motion/provenance_json.h"

#include "core/error.h"

namespace c2g2::detail {

nlohmann::ordered_json provenance_to_json(const std::map<std::string, std::string>& provenance) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, value] : provenance) out[key] = value;
  return out;
}

std::map<std::string, std::string> provenance_from_json(const nlohmann::json& value, const std::string& label,
                                                        const std::string& where) {
  if (!value.is_object()) fail(ErrorCode::kParse, label + ": " + where + " must be an object of strings");
  std::map<std::string, std::string> out;
  for (const auto& [key, entry] : value.items()) {
    if (!entry.is_string())
      fail(ErrorCode::kParse, label + ": " + where + " entry '" + key + "' must be a string, got " + entry.type_name());
    out[key] = entry.get<std::string>();
  }
  return out;
}

}  // namespace c2g2::detail
