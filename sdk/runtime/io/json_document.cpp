#include "io/json_document.h"

#include "core/error.h"

namespace c2g2 {
namespace {

template <class Json>
Json parse_checked(std::string_view text, const std::string& label) {
  check_json_depth(text, label);
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    fail(ErrorCode::kParse, label + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

void check_json_depth(std::string_view text, const std::string& label) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        fail(ErrorCode::kParse, label + ": JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                                    " levels (at byte " + std::to_string(i) + ")");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

nlohmann::json parse_json_document(std::string_view text, const std::string& label) {
  return parse_checked<nlohmann::json>(text, label);
}

nlohmann::ordered_json parse_ordered_json_document(std::string_view text, const std::string& label) {
  return parse_checked<nlohmann::ordered_json>(text, label);
}

}  // namespace c2g2
