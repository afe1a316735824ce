// Provenance (string → string) as a JSON object; shared by both motion formats.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace c2g2::detail {

nlohmann::ordered_json provenance_to_json(const std::map<std::string, std::string>& provenance);
// Throws kParse "<label>: <where> ..." unless `value` is an object of strings.
std::map<std::string, std::string> provenance_from_json(const nlohmann::json& value, const std::string& label,
                                                        const std::string& where);

}  // namespace c2g2::detail
