// Validates JSON documents against the project's JSON Schemas (valijson).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace c2g2::test {

// Path of assets_schema/<name> in the source tree.
std::string schema_path(const std::string& name);
// Every violation as "<where>: <description>"; empty when `doc` is valid.
std::vector<std::string> schema_errors(const std::string& schema_name, const nlohmann::json& doc);
std::string joined(const std::vector<std::string>& lines);

}  // namespace c2g2::test
