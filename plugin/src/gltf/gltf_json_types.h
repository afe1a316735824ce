// The glTF readers index the JSON by the schema's types; a field of another
// type (a number for an array, a string for an offset) makes nlohmann throw a
// type error, which here becomes kParse naming the file and the place.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "core/error.h"

namespace c2g2 {

template <class Read>
auto json_types_checked(const std::string& where, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    fail(ErrorCode::kParse, where + ": a glTF field has the wrong type (" + e.what() + ")");
  }
}

}  // namespace c2g2
