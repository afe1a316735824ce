#include "schema_validation.h"

#include <map>
#include <memory>
#include <mutex>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "io/atomic_file.h"

namespace c2g2::test {

std::string schema_path(const std::string& name) { return std::string(C2G2_SCHEMA_DIR) + "/" + name; }

std::vector<std::string> schema_errors(const std::string& schema_name, const nlohmann::json& doc) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<valijson::Schema>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& schema = cache[schema_name];
  if (!schema) {
    const nlohmann::json schema_doc = nlohmann::json::parse(read_file(schema_path(schema_name), 1 << 20));
    schema = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser;
    parser.populateSchema(valijson::adapters::NlohmannJsonAdapter(schema_doc), *schema);
  }
  valijson::Validator validator;
  valijson::ValidationResults results;
  std::vector<std::string> errors;
  if (!validator.validate(*schema, valijson::adapters::NlohmannJsonAdapter(doc), &results)) {
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
      std::string where;
      for (const std::string& part : error.context) where += part;
      errors.push_back(where + ": " + error.description);
    }
  }
  return errors;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace c2g2::test
