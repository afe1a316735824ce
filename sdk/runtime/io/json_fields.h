// Typed, range-checked access to the fields of a parsed JSON document, with
// errors of the form "<label>: field '<path>' <why>" (kParse).
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/float32.h"

namespace c2g2 {

class JsonFields {
 public:
  using json = nlohmann::json;
  explicit JsonFields(std::string label) : label_(std::move(label)) {}

  [[noreturn]] void bad(const std::string& path, const std::string& why) const {
    fail(ErrorCode::kParse, label_ + ": field '" + path + "' " + why);
  }
  const json& object(const json& parent, const std::string& key, const std::string& path) const {
    const json& v = present(parent, key, path);
    if (!v.is_object()) bad(path, "must be an object");
    return v;
  }
  // Names, identifiers and paths: a string field longer than this is damage,
  // and it would otherwise travel on into every motion's provenance.
  static constexpr size_t kMaxStringBytes = 4096;
  std::string string(const json& parent, const std::string& key, const std::string& path) const {
    const json& v = present(parent, key, path);
    if (!v.is_string()) bad(path, "must be a string");
    const auto& text = v.get_ref<const std::string&>();
    if (text.size() > kMaxStringBytes)
      bad(path, "is " + std::to_string(text.size()) + " bytes long, more than " + std::to_string(kMaxStringBytes));
    return text;
  }
  int64_t integer(const json& parent, const std::string& key, const std::string& path, int64_t lo, int64_t hi) const {
    const json& v = present(parent, key, path);
    if (!v.is_number_integer()) bad(path, "must be an integer");
    const int64_t x = v.get<int64_t>();
    if (x < lo || x > hi)
      bad(path, "is " + std::to_string(x) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  double number(const json& parent, const std::string& key, const std::string& path, double lo, double hi) const {
    const json& v = present(parent, key, path);
    if (!v.is_number()) bad(path, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) bad(path, "is out of range");
    return x;
  }
  // An array of exactly `count` finite numbers in float32's range.
  std::vector<float> floats(const json& parent, const std::string& key, const std::string& path, int64_t count) const {
    const json& v = present(parent, key, path);
    if (!v.is_array()) bad(path, "must be an array");
    if (static_cast<int64_t>(v.size()) != count)
      bad(path, "has " + std::to_string(v.size()) + " values, expected " + std::to_string(count));
    std::vector<float> out;
    for (size_t i = 0; i < v.size(); ++i) {
      const std::optional<float> x = v[i].is_number() ? to_float32(v[i].get<double>()) : std::nullopt;
      if (!x) bad(path, "must hold finite float32 numbers; element " + std::to_string(i) + " is " + v[i].dump());
      out.push_back(*x);
    }
    return out;
  }
  // The same for optional fields: `fallback` when the key is absent.
  int64_t integer_or(const json& parent, const std::string& key, const std::string& path, int64_t lo, int64_t hi,
                     int64_t fallback) const {
    return parent.contains(key) ? integer(parent, key, path, lo, hi) : fallback;
  }
  double number_or(const json& parent, const std::string& key, const std::string& path, double lo, double hi,
                   double fallback) const {
    return parent.contains(key) ? number(parent, key, path, lo, hi) : fallback;
  }
  std::string string_or(const json& parent, const std::string& key, const std::string& path,
                        const std::string& fallback) const {
    return parent.contains(key) ? string(parent, key, path) : fallback;
  }

 private:
  const json& present(const json& parent, const std::string& key, const std::string& path) const {
    if (!parent.contains(key)) bad(path, "is missing");
    return parent.at(key);
  }
  std::string label_;
};

}  // namespace c2g2
